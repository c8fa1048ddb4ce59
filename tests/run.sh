#!/usr/bin/env bash
# The project's test command: configure a fresh build, build it, run every test.
#
#   ./tests/run.sh [BUILD_DIR]     (default build-test, relative to the repository)
#
# After the Release build's tests it checks the shared library's ABI against
# abi/granular.abi (BUILD_DIR-abi, tests/scripts/check_abi.sh), then, unless
# GRN_QUICK=1: runs the suite again built with AddressSanitizer and
# UndefinedBehaviorSanitizer (BUILD_DIR-asan), the test programs under
# valgrind (tests/scripts/valgrind.sh says which), cppcheck and clang-tidy
# (BUILD_DIR-lint), the line coverage of src/ (BUILD_DIR-cov, at least 90%)
# and a cross-build for Windows with MinGW-w64 (BUILD_DIR-win,
# tests/scripts/check_windows.sh).
#
# Works from any directory. On Debian it first installs what the build and the
# tests need and is missing (libcmocka-dev, pkg-config, the checking tools,
# MinGW-w64, and the compiler, CMake and binutils on a bare machine), as root
# or through sudo. Exits non-zero on any failure.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
build_dir=${1:-build-test}
jobs=$(nproc)

# ---- dependencies --------------------------------------------------------------
missing=()
for tool_package in cmake:cmake cc:build-essential make:build-essential \
                    readelf:binutils pkg-config:pkg-config valgrind:valgrind \
                    abidiff:abigail-tools cppcheck:cppcheck clang-tidy:clang-tidy \
                    gcovr:gcovr x86_64-w64-mingw32-gcc-posix:gcc-mingw-w64-x86-64; do
    command -v "${tool_package%%:*}" >/dev/null || missing+=("${tool_package#*:}")
done
[ -e /usr/include/cmocka.h ] || missing+=(libcmocka-dev)

if [ ${#missing[@]} -gt 0 ]; then
    if [ "$(id -u)" -eq 0 ]; then
        as_root=()
    elif command -v sudo >/dev/null; then
        as_root=(sudo)
    else
        echo "run.sh: missing ${missing[*]}; run as root or install them" >&2
        exit 1
    fi
    command -v apt-get >/dev/null || {
        echo "run.sh: missing ${missing[*]} and no apt-get to install them" >&2
        exit 1
    }
    echo "run.sh: installing ${missing[*]}"
    "${as_root[@]}" apt-get update
    "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y "${missing[@]}"
fi

# ---- configure, build, test ------------------------------------------------------
if [ -e "$build_dir" ] && [ ! -e "$build_dir/CMakeCache.txt" ]; then
    echo "run.sh: $build_dir exists and is not a build directory; not deleting it" >&2
    exit 1
fi
rm -rf -- "$build_dir"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DGRN_WERROR=ON
cmake --build "$build_dir" --parallel "$jobs"
ctest --test-dir "$build_dir" --output-on-failure --no-tests=error --parallel "$jobs"

# ---- ABI, sanitizers and valgrind -----------------------------------------------------
tests/scripts/check_abi.sh . "$build_dir-abi"
if [ "${GRN_QUICK:-0}" != 1 ]; then
    tests/scripts/sanitize.sh . "$build_dir-asan"
    tests/scripts/valgrind.sh "$build_dir"
    tests/scripts/static_analysis.sh . "$build_dir-lint"
    tests/scripts/coverage.sh . "$build_dir-cov" 90
    tests/scripts/check_windows.sh . "$build_dir-win"
fi
