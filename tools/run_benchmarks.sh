#!/usr/bin/env bash
# Builds the host preset and runs every benchmark program, printing figures.
# Figures, not pass/fail: compare them against the targets in the issues.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
cmake --preset host >/dev/null
cmake --build --preset host -j "$(nproc)"
for b in build/host/bench/*; do
  [ -x "$b" ] || continue
  echo "=== $(basename "$b")"
  "$b" --benchmark_min_time=0.2 "$@"
done
tools/size_report.sh
