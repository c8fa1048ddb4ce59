#!/usr/bin/env bash
# Mutation testing: does the test suite notice small bugs in src/?
#
#   tests/mutation/run.sh [SCRATCH_DIR [MUTANT_ID...]]
#
# Each mutant of tests/mutation/mutants.txt (a one-line change to one file
# of src/ that a reviewer would call a bug) is applied in turn to a copy of
# the source tree in SCRATCH_DIR, which is rebuilt incrementally and tested
# with ctest, stopping at the first failing test. The copy is built with the
# static library only and without the example programs (so without their
# command-line test), and the packaging tests (label "package") are left
# out: they check the install and the shared library's exports, not what
# src/ computes, and relinking and installing for every mutant would double
# its time.
# One line per mutant says which test killed it or that it survived; the
# last line gives the kill rate over the mutants not marked equivalent. The
# script exits non-zero when that rate is below GRN_MUTATION_THRESHOLD
# percent (default 95), when the unmutated copy fails a test, or when a
# mutant's text is not found exactly once or does not compile.
#
# SCRATCH_DIR must lie outside the source tree or in an ignored folder of it
# (the build folder); without it a temporary directory is used and removed.
# The copy holds the tracked and the untracked, not ignored files of the
# working tree, as they are now. MUTANT_IDs run only those mutants.
#
# Environment: GRN_MUTATION_JOBS (build and test parallelism, default nproc),
# GRN_MUTATION_TIMEOUT (seconds for one mutant's ctest run, default 60;
# a mutant that runs longer counts as killed by the timeout),
# GRN_MUTATION_THRESHOLD (percent, default 95), CC (the compiler).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
list="$here/mutants.txt"
jobs=${GRN_MUTATION_JOBS:-$(nproc)}
timeout_s=${GRN_MUTATION_TIMEOUT:-60}
threshold=${GRN_MUTATION_THRESHOLD:-95}

say() { echo "mutation: $*"; }
die() { echo "mutation: FAILED: $*" >&2; exit 1; }

for tool in cmake ctest git tar setsid; do
    command -v "$tool" >/dev/null || die "'$tool' not found on PATH"
done

# ---- scratch space ------------------------------------------------------------
if [ $# -ge 1 ]; then
    scratch=$1
    shift
    mkdir -p -- "$scratch"
    scratch=$(cd "$scratch" && pwd)
    case "$scratch/" in
    "$root"/*)
        git -C "$root" check-ignore -q -- "$scratch" ||
            die "$scratch is inside the source tree and not ignored by git"
        ;;
    esac
    cleanup() { :; }
else
    scratch=$(mktemp -d)
    cleanup() { rm -rf -- "$scratch"; }
fi
trap cleanup EXIT
tree="$scratch/tree"
build="$scratch/build"
logs="$scratch/logs"
pristine="$scratch/pristine" # the files the mutants change, as they were
rm -rf -- "$tree" "$logs"
mkdir -p -- "$tree" "$logs"

# ---- the mutant list --------------------------------------------------------------
# Records of "key value" lines; a record starts with "mutant ID" and has
# file, from, to and why, and optionally "equivalent REASON" and "first
# TEST[,TEST...]" (the tests that killed it last time: they run first, alone,
# and only when they all pass does the whole suite run; a speed-up, never a
# verdict of its own). Blank lines and lines starting with # are ignored.
ids=() files=() froms=() tos=() whys=() equivs=() firsts=()
add_record()
{
    [ -n "${m_id:-}" ] || return 0
    [ -n "$m_file" ] && [ -n "$m_from" ] && [ -n "$m_why" ] ||
        die "$list: mutant $m_id lacks file, from or why"
    ids+=("$m_id") files+=("$m_file") froms+=("$m_from") tos+=("$m_to")
    whys+=("$m_why") equivs+=("$m_equiv") firsts+=("$m_first")
}
m_id='' m_file='' m_from='' m_to='' m_why='' m_equiv='' m_first=''
while IFS= read -r line || [ -n "$line" ]; do
    case "$line" in '' | '#'*) continue ;; esac
    line=${line#"${line%%[![:space:]]*}"}
    key=${line%%[[:space:]]*}
    value=${line#"$key"}
    value=${value#"${value%%[![:space:]]*}"}
    case "$key" in
    mutant)
        add_record
        m_id=$value m_file='' m_from='' m_to='' m_why='' m_equiv='' m_first=''
        ;;
    file) m_file=$value ;;
    from) m_from=$value ;;
    to) m_to=$value ;;
    why) m_why=$value ;;
    equivalent) m_equiv=$value ;;
    first) m_first=$value ;;
    *) die "$list: unknown key '$key'" ;;
    esac
done <"$list"
add_record

selected=()
if [ $# -eq 0 ]; then
    selected=("${!ids[@]}")
else
    for want in "$@"; do
        found=''
        for i in "${!ids[@]}"; do
            [ "${ids[$i]}" = "$want" ] && found=$i
        done
        [ -n "$found" ] || die "no mutant '$want' in $list"
        selected+=("$found")
    done
fi

# ---- copy, build and test the unmutated tree -----------------------------------
# Fresh modification times (tar -m): everything in the copy is newer than
# any object a previous run left in the build folder.
git -C "$root" ls-files -z --cached --others --exclude-standard |
    (cd "$root" && tar --null -T - -cf -) | tar -x -m -C "$tree"
rm -rf -- "$pristine"
for i in "${selected[@]}"; do
    f=${files[$i]}
    [ -f "$tree/$f" ] || die "mutant ${ids[$i]}: no file $f"
    mkdir -p -- "$pristine/$(dirname "$f")"
    cp -- "$tree/$f" "$pristine/$f"
done

# Each mutant relinks every test program: Ninja and lld, where they are
# installed, halve the time of a rebuild.
generator=() linker=()
command -v ninja >/dev/null && generator=(-G Ninja)
if command -v ld.lld >/dev/null &&
   echo 'int main(void) { return 0; }' |
   "${CC:-cc}" -x c - -fuse-ld=lld -o "$scratch/lld-check" >/dev/null 2>&1; then
    linker=(-DCMAKE_EXE_LINKER_FLAGS=-fuse-ld=lld)
fi
if [ -e "$build/CMakeCache.txt" ] &&
   ! grep -qx "CMAKE_GENERATOR:INTERNAL=${generator[1]:-Unix Makefiles}" "$build/CMakeCache.txt"; then
    rm -rf -- "$build" # made with another generator
fi
say "building the copy in $build"
cmake -S "$tree" -B "$build" "${generator[@]}" "${linker[@]}" -DCMAKE_BUILD_TYPE=Release \
    -DGRN_WERROR=ON -DGRN_BUILD_SHARED=OFF -DGRN_BUILD_EXAMPLES=OFF \
    >"$logs/configure.log" 2>&1 || die "configure failed (see $logs/configure.log)"

build_copy() { cmake --build "$build" --parallel "$jobs" >"$1" 2>&1; }

# build_tests LOG TEST,TEST...: only the library and those test programs (a
# name that is not a program of the build fails it, and the caller builds
# everything).
build_tests() { cmake --build "$build" --parallel "$jobs" --target ${2//,/ } >"$1" 2>&1; }

# run_ctest LOG [TEST,TEST...]: ctest with the package tests left out (or
# only the tests named, none of them an error if missing), stopping at the
# first failure, in a process group of its own that is killed after
# timeout_s. Status 0 when every test passed, 124 on timeout, else ctest's.
run_ctest()
{
    local log=$1 pid waited=0 only=(--no-tests=error)
    [ -z "${2:-}" ] || only=(-R "^(${2//,/|})\$" --no-tests=ignore)
    rm -f -- "$build/Testing/Temporary/CTestCostData.txt" # definition order
    setsid ctest --test-dir "$build" --parallel "$jobs" --label-exclude package \
        --stop-on-failure "${only[@]}" >"$log" 2>&1 &
    pid=$!
    while kill -0 "$pid" 2>/dev/null; do
        if [ "$waited" -ge "$((timeout_s * 10))" ]; then
            kill -KILL -- "-$pid" 2>/dev/null || true
            wait "$pid" 2>/dev/null || true
            return 124
        fi
        sleep 0.1
        waited=$((waited + 1))
    done
    wait "$pid"
}

# The tests a ctest log reports as failed, comma-separated.
failed_tests()
{
    sed -n 's/^[[:space:]]*[0-9]* - \([^ ]*\) (.*)$/\1/p' "$1" | paste -sd, -
}

build_copy "$logs/build.log" || die "the unmutated copy does not build (see $logs/build.log)"
run_ctest "$logs/baseline.log" ||
    die "the unmutated copy fails: $(failed_tests "$logs/baseline.log") (see $logs/baseline.log)"
say "unmutated copy: every test passes"

# ---- the mutants ---------------------------------------------------------------
# apply_mutant I: replace the one occurrence of from by to in the file.
apply_mutant()
{
    local i=$1 path="$tree/${files[$1]}" text rest
    text=$(<"$path")
    rest=${text#*"${froms[$i]}"}
    [ "$rest" != "$text" ] || die "mutant ${ids[$i]}: '${froms[$i]}' not found in ${files[$i]}"
    [ "${rest#*"${froms[$i]}"}" = "$rest" ] ||
        die "mutant ${ids[$i]}: '${froms[$i]}' occurs more than once in ${files[$i]}"
    printf '%s\n' "${text/"${froms[$i]}"/"${tos[$i]}"}" >"$path"
}

# Restore the file with a new modification time, so the next build
# recompiles it.
restore_file() { cp -- "$pristine/$1" "$tree/$1"; }

killed=0 survived=0 counted=0 equiv_killed=0
survivors=()
start=$SECONDS
for i in "${selected[@]}"; do
    id=${ids[$i]} f=${files[$i]} log="$logs/${ids[$i]}.log"
    apply_mutant "$i"
    status=0
    # the tests that killed it last time, built and run alone first; then,
    # if they all pass, everything
    if [ -n "${firsts[$i]}" ] && build_tests "$log.build" "${firsts[$i]}"; then
        run_ctest "$log" "${firsts[$i]}" || status=$?
    fi
    if [ "$status" -eq 0 ]; then
        if ! build_copy "$log.build"; then
            restore_file "$f"
            die "mutant $id does not compile (see $log.build)"
        fi
        run_ctest "$log" || status=$?
    fi
    restore_file "$f"
    if [ "$status" -eq 0 ]; then
        verdict="survived"
    elif [ "$status" -eq 124 ]; then
        verdict="killed by the timeout (${timeout_s} s)"
    else
        by=$(failed_tests "$log")
        verdict="killed by ${by:-ctest (status $status)}"
    fi
    if [ -n "${equivs[$i]}" ]; then
        if [ "$status" -eq 0 ]; then
            printf '%-34s %-24s equivalent (survived): %s\n' "$id" "$f" "${equivs[$i]}"
        else
            printf '%-34s %-24s marked equivalent but %s\n' "$id" "$f" "$verdict"
            equiv_killed=$((equiv_killed + 1))
        fi
        continue
    fi
    counted=$((counted + 1))
    if [ "$status" -eq 0 ]; then
        survived=$((survived + 1))
        survivors+=("$id")
        printf '%-34s %-24s SURVIVED: %s\n' "$id" "$f" "${whys[$i]}"
    else
        killed=$((killed + 1))
        printf '%-34s %-24s %s\n' "$id" "$f" "$verdict"
    fi
done

# The build folder is left holding the unmutated library.
build_copy "$logs/final.log" || die "the restored copy does not build"

elapsed=$((SECONDS - start))
summary="mutation: $killed of $counted mutants killed ($((killed * 100 / (counted ? counted : 1)))"
summary+=".$(((killed * 1000 / (counted ? counted : 1)) % 10)) %)"
summary+=", $survived survived${survivors[*]:+ (${survivors[*]})}"
summary+=", $((${#selected[@]} - counted)) equivalent not counted; threshold ${threshold} %; ${elapsed} s"
[ "$equiv_killed" -eq 0 ] || summary+="; $equiv_killed marked equivalent were killed: not equivalent"
echo "$summary"
[ "$equiv_killed" -eq 0 ] || exit 1
[ "$((killed * 100))" -ge "$((threshold * counted))" ] || exit 1
