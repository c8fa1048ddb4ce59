#!/usr/bin/env bash
# Usage: check_windows.sh SOURCE_DIR BUILD_DIR
# Cross-builds the library, the examples and the benchmarks for 64-bit
# Windows with MinGW-w64 (cmake/mingw-w64-x86_64.cmake) with warnings as
# errors, installs them into BUILD_DIR/prefix, then builds tests/consumer
# against the install through find_package, linking both granular::granular
# (the DLL) and granular::granular_static with automatic data imports
# disabled, as MSVC links: the exported variables (grn_force_hertz, ...) then
# resolve only if export.h declares them dllimport for the DLL and plain for
# the static library (GRN_STATIC, set by the static target). The programs
# are not run (no Windows here).
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

source_dir=$(canonical "$1") build_dir=$2
toolchain=$source_dir/cmake/mingw-w64-x86_64.cmake
need x86_64-w64-mingw32-gcc-posix cmake
rm -rf -- "$build_dir"
mkdir -p -- "$build_dir"
build_dir=$(canonical "$build_dir") # the consumer's CMAKE_PREFIX_PATH must be absolute
cmake -S "$source_dir" -B "$build_dir/lib" "-DCMAKE_TOOLCHAIN_FILE=$toolchain" \
    -DCMAKE_BUILD_TYPE=Release -DGRN_WERROR=ON -DGRN_BUILD_TESTS=OFF
cmake --build "$build_dir/lib" --parallel "$(nproc)"
env -u DESTDIR cmake --install "$build_dir/lib" --prefix "$build_dir/prefix"

cmake -S "$source_dir/tests/consumer" -B "$build_dir/consumer" "-DCMAKE_TOOLCHAIN_FILE=$toolchain" \
    "-DCMAKE_PREFIX_PATH=$build_dir/prefix" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_EXE_LINKER_FLAGS=-Wl,--disable-auto-import
cmake --build "$build_dir/consumer"
for exe in granular_consumer.exe granular_consumer_static.exe; do
    [ -f "$build_dir/consumer/$exe" ] || die "$exe was not built"
done
# the DLLs an executable imports, read whole (grep -q in a pipe would cut it)
imports()
{
    x86_64-w64-mingw32-objdump -p "$build_dir/consumer/$1" | sed -n 's/^[[:space:]]*DLL Name: //p'
}
shared_imports=$(imports granular_consumer.exe)
static_imports=$(imports granular_consumer_static.exe)
grep -qx libgranular.dll <<<"$shared_imports" ||
    die "granular_consumer.exe does not import libgranular.dll"
if grep -q '^libgranular' <<<"$static_imports"; then
    die "granular_consumer_static.exe imports libgranular although it was linked with the static library"
fi
echo "check_windows.sh: the library, examples and consumers cross-build for Windows"
