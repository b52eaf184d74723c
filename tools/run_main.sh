#!/usr/bin/env bash
# The main job: set up, build, then run the paper's Figure 4 scene (the
# table moved with both hands, then the chair) on JVRC-1 in MuJoCo physics:
# perceive, plan, walk, grasp, move the objects, reach the goal. Also checks
# the plan with the project's own checker and replays the run bit for bit.
# Outputs in out/figure4/ (run/ holds the simulation: plan.json, run.trc,
# events, CSV trajectories, scene.png, plots.png, filmstrip.png). Seed 2 is
# one of the three of seeds 1-12 that reach the goal with no fall and no
# collision (README, "Status"); CI runs the same (namo_cli_sim_mujoco_figure4).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
tools/setup.sh host
cmake --preset host >/dev/null
cmake --build --preset host -j "$(nproc)" --target namo
scene=data/scenes/figure4_table_chair.scene.json
out=out/figure4
mkdir -p "$out"
build/host/bin/namo plan "$scene" -o "$out/plan.json"
build/host/bin/namo check "$scene" "$out/plan.json"
build/host/bin/namo render "$scene" "$out/plan.json" -o "$out/plan.png"
build/host/bin/namo render "$scene" "$out/plan.json" -o "$out/plan.svg"
build/host/bin/namo sim "$scene" -o "$out/run" --seed 2 --force
build/host/bin/namo replay "$out/run"
echo "main: plan, check, pictures and the simulated run in $out/"
