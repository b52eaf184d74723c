#!/usr/bin/env bash
# The main job: set up, build, then plan the paper's Figure 4 scene (a table
# pulled with both hands and a chair pushed), check the plan with the
# project's own checker and draw it. Outputs in out/figure4/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
tools/setup.sh host
cmake --preset host >/dev/null
cmake --build --preset host -j "$(nproc)" --target namo
scene=data/scenes/figure4.scene.json
out=out/figure4
mkdir -p "$out"
build/host/bin/namo plan "$scene" -o "$out/plan.json"
build/host/bin/namo check "$scene" "$out/plan.json"
build/host/bin/namo render "$scene" "$out/plan.json" -o "$out/plan.png"
build/host/bin/namo render "$scene" "$out/plan.json" -o "$out/plan.svg"
echo "main: plan, check and pictures in $out/"
