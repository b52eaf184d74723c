#!/usr/bin/env bash
# Builds libccd 2.1 from Debian's source package as a static, double-precision
# library for a cross target, with the project's determinism flags (Debian's
# arm64 binary contains fused multiply-adds and would not match x86-64).
# Usage: tools/deps/build_libccd.sh aarch64|cortex-m7
# Installs into build/deps/<target>. Idempotent: skips when already built.
set -euo pipefail
target=${1:?usage: build_libccd.sh aarch64|cortex-m7}
root=$(cd "$(dirname "$0")/../.." && pwd)
deps=$root/build/deps
prefix=$deps/$target
case $target in
  aarch64) toolchain=$root/cmake/toolchain-aarch64.cmake ;;
  cortex-m7) toolchain=$root/cmake/toolchain-cortex-m7.cmake ;;
  *) echo "build_libccd.sh: unknown target '$target'" >&2; exit 2 ;;
esac
if [ -f "$prefix/lib/libccd.a" ] && [ -f "$prefix/lib/ccd/ccd-config.cmake" ]; then
  echo "libccd for $target: already in $prefix"
  exit 0
fi

# Fetch the source package through a private deb-src list: the system's apt
# sources are left untouched.
src=$deps/src
if [ ! -f "$src/libccd-2.1/CMakeLists.txt" ]; then
  apt_dir=$deps/apt
  mkdir -p "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial" "$src"
  sed 's/^Types: deb$/Types: deb-src/' /etc/apt/sources.list.d/debian.sources > "$apt_dir/deb-src.sources"
  opts=(-o Dir::Etc::SourceList=/dev/null -o Dir::Etc::SourceParts="$apt_dir"
        -o Dir::State::Lists="$apt_dir/lists" -o Dir::Cache="$apt_dir/cache")
  apt-get "${opts[@]}" update -qq
  (cd "$src" && apt-get "${opts[@]}" source --download-only libccd=2.1-2 -qq 2>/dev/null ||
                apt-get "${opts[@]}" source --download-only libccd -qq)
  tar -C "$src" -xzf "$src"/libccd_2.1.orig.tar.gz
fi

# CFLAGS (not CMAKE_C_FLAGS) so the toolchain file's CPU flags are kept.
rm -rf "$deps/build-ccd-$target"
CFLAGS="-ffp-contract=off -fno-fast-math -ffunction-sections -fdata-sections" \
cmake -S "$src/libccd-2.1" -B "$deps/build-ccd-$target" -G Ninja \
  -DCMAKE_TOOLCHAIN_FILE="$toolchain" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_INSTALL_PREFIX="$prefix" -DCMAKE_INSTALL_LIBDIR=lib \
  -DBUILD_SHARED_LIBS=OFF -DENABLE_DOUBLE_PRECISION=ON -DBUILD_TESTING=OFF \
  -Wno-deprecated >/dev/null
cmake --build "$deps/build-ccd-$target" >/dev/null
cmake --install "$deps/build-ccd-$target" >/dev/null
grep -q '#define CCD_DOUBLE' "$prefix/include/ccd/config.h"
echo "libccd for $target: built into $prefix"
