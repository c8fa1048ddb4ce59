#!/usr/bin/env bash
# Usage: fuzz_seeds.sh SOURCE_DIR BUILD_DIR
# Builds the libFuzzer targets of tests/fuzz with Clang (GRN_FUZZ=ON, warnings
# as errors) and replays their seed inputs once each through ctest, so that
# the targets keep building against the API and their checks hold on the
# seeds. No fuzzing (tests/fuzz/README.md says how to fuzz).
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

source_dir=$1 build_dir=$2
need clang cmake ctest
rm -rf -- "$build_dir"
CC=clang cmake -S "$source_dir" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DGRN_WERROR=ON \
    -DGRN_FUZZ=ON -DGRN_BUILD_TESTS=OFF -DGRN_BUILD_EXAMPLES=OFF
cmake --build "$build_dir" --parallel "$(nproc)"
ctest --test-dir "$build_dir/tests/fuzz" --output-on-failure --no-tests=error
