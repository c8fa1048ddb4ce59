#!/usr/bin/env bash
# Every cmocka test program under valgrind memcheck: no error and no leak
# (definite, indirect or possible). test_scene and test_stepsize_sweep run
# the measurement protocol on full-size Y scenes (the latter on the paper's
# whole sweep, many times), and test_sleep compares sleeping with dense
# stepping on full-size scenes (6.5 minutes under valgrind on a 2-core AMD
# EPYC, half the whole CI run); they are left to the sanitizer build, which
# covers the same code, and the other programs here step with sleeping
# grains too (the default).
#
#   valgrind.sh BUILD_DIR
set -euo pipefail
build=$1
skip=" test_scene test_stepsize_sweep test_sleep "
failed=0
count=0
for program in "$build"/tests/test_*; do
    [ -x "$program" ] && [ -f "$program" ] || continue
    name=$(basename "$program")
    case "$skip" in *" $name "*) continue ;; esac
    count=$((count + 1))
    log="$build/valgrind-$name.log"
    if valgrind -q --error-exitcode=99 --leak-check=full \
        --errors-for-leak-kinds=definite,indirect,possible \
        "$program" >"$log" 2>&1; then
        echo "valgrind: $name: no errors, no leaks"
    else
        echo "valgrind: $name: FAILED (see $log)"
        tail -n 40 "$log"
        failed=$((failed + 1))
    fi
done
echo "valgrind: $((count - failed)) passed, $failed failed"
[ "$failed" -eq 0 ]
