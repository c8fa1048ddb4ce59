#!/usr/bin/env bash
# Every cmocka test program under valgrind memcheck: no error and no leak
# (definite, indirect or possible). test_scene and test_stepsize_sweep run
# the measurement protocol on full-size Y scenes (the latter on the paper's
# whole sweep, many times), and test_sleep compares sleeping with dense
# stepping on full-size scenes (6.5 minutes under valgrind on a 2-core AMD
# EPYC, half the whole CI run); they are left to the sanitizer build, which
# covers the same code, and the other programs here step with sleeping
# grains too (the default). test_alloc_failure reruns its scenarios once per
# allocation (215 s under valgrind, 40 % of the stage); it counts every
# allocation and free itself, failing on any leak, and runs under
# AddressSanitizer's leak checker in the sanitizer stage. The programs run
# as many at a time as there are cores.
#
#   valgrind.sh BUILD_DIR
set -euo pipefail
build=$1
skip=" test_scene test_stepsize_sweep test_sleep test_alloc_failure "
jobs=$(nproc 2>/dev/null || echo 2)

# one program under memcheck: its verdict in BUILD/valgrind-NAME.result
check_one()
{
    local program=$1 name log start verdict=failed
    name=$(basename "$program")
    log="$build/valgrind-$name.log"
    start=$SECONDS
    if valgrind -q --error-exitcode=99 --leak-check=full \
        --errors-for-leak-kinds=definite,indirect,possible \
        "$program" >"$log" 2>&1; then
        verdict=ok
    fi
    echo "$verdict $((SECONDS - start))" >"$build/valgrind-$name.result"
}

programs=()
for program in "$build"/tests/test_*; do
    [ -x "$program" ] && [ -f "$program" ] || continue
    name=$(basename "$program")
    case "$skip" in *" $name "*) continue ;; esac
    programs+=("$program")
    rm -f "$build/valgrind-$name.result"
done

# as many programs at once as there are cores (each runs single-threaded
# under valgrind), the verdicts printed in order afterwards
running=0
for program in "${programs[@]}"; do
    check_one "$program" &
    running=$((running + 1))
    if [ "$running" -ge "$jobs" ]; then
        wait -n || true
        running=$((running - 1))
    fi
done
wait

failed=0
for program in "${programs[@]}"; do
    name=$(basename "$program")
    read -r verdict seconds <"$build/valgrind-$name.result" || verdict=failed
    if [ "$verdict" = ok ]; then
        echo "valgrind: $name: no errors, no leaks (${seconds} s)"
    else
        echo "valgrind: $name: FAILED (see $build/valgrind-$name.log)"
        tail -n 40 "$build/valgrind-$name.log"
        failed=$((failed + 1))
    fi
done
echo "valgrind: $((${#programs[@]} - failed)) passed, $failed failed"
[ "$failed" -eq 0 ]
