#!/usr/bin/env bash
# Installs what the project needs from Debian's packages (apt-get) and builds
# libccd from Debian's source package for the cross targets.
# Usage: tools/setup.sh [host|all]   (default: all)
#   host: host build, tests and tools
#   all:  host plus aarch64 and Cortex-M7 cross toolchains and emulators
set -euo pipefail
what=${1:-all}
root=$(cd "$(dirname "$0")/.." && pwd)
lists=("$root/tools/setup/host-packages.txt")
[ "$what" = all ] && lists+=("$root/tools/setup/cross-packages.txt")

mapfile -t wanted < <(grep -hvE '^\s*(#|$)' "${lists[@]}")
missing=()
for pkg in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd=sudo
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
echo "setup: ${#wanted[@]} Debian packages present"

if [ "$what" = all ]; then
  "$root/tools/deps/build_libccd.sh" aarch64
  "$root/tools/deps/build_libccd.sh" cortex-m7
fi
