#!/usr/bin/env bash
# All benchmarks in one go (benchmarks print figures; they are never tests):
# builds the project in Release and runs bench_chain, bench_sleep,
# bench_sweep, bench_awake and bench_network, writing their CSV into OUT
# (default build-bench/results).
# With --peer it also runs the LAMMPS / scipy comparison (bench/peer/run.sh,
# which installs those tools with apt-get if missing).
#
#   bench/run.sh [--peer]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build=${BUILD:-build-bench}
out=${OUT:-$build/results}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DGRN_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" --parallel "$(nproc)" >/dev/null
mkdir -p "$out"
echo "machine: $(nproc) cores, $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)"
for run in "examples/bench_chain" "examples/bench_sleep --csv" "bench/bench_sweep --csv" \
    "bench/bench_awake --csv" "bench/bench_network --csv"; do
    program=${run%% *}
    name=$(basename "$program")
    echo "== $name"
    # shellcheck disable=SC2086
    "$build/$program" ${run#"$program"} | tee "$out/$name.csv"
done
if [ "${1:-}" = --peer ]; then
    echo "== peer comparison"
    bash bench/peer/run.sh
fi
echo "bench/run.sh: CSV files in $out"
