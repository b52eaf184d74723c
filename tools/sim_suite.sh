#!/usr/bin/env bash
# Simulates every scene of data/scenes (or those given) end to end with
# `namo sim` and prints one line per scene plus a tally: goal reached,
# collision-free, and how the others stopped. Figures, not pass/fail.
# Usage: tools/sim_suite.sh [--seed N] [--plant kinematic|mujoco] [--bin PATH] [SCENE.json ...]
# (--plant passes through to namo sim; its default otherwise)
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seed=1
plant=()
bin="$root/build/host/bin/namo"
while [ $# -gt 0 ]; do
  case "$1" in
    --seed) seed=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --plant) plant=(--plant "$2"); shift 2 ;;
    *) break ;;
  esac
done
scenes=("$@")
[ ${#scenes[@]} -eq 0 ] && scenes=("$root"/data/scenes/*.scene.json)
[ -x "$bin" ] || { echo "sim_suite: no $bin (build the host preset first)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
total=0 reached=0 clean=0 reachedClean=0
for s in "${scenes[@]}"; do
  name=$(basename "$s" .scene.json)
  line=$(timeout 600 "$bin" sim "$s" --seed "$seed" "${plant[@]}" --no-pictures -q -o "$out/$name" 2>&1 | grep ": goal " | tail -1)
  total=$((total + 1))
  hit=1
  case "$line" in *"collisions robot 0 object 0 ticks"*) hit=0 ;; esac
  ok=1
  case "$line" in *": goal reached"*) ok=0 ;; esac
  [ $ok -eq 0 ] && reached=$((reached + 1))
  [ $hit -eq 0 ] && clean=$((clean + 1))
  [ $ok -eq 0 ] && [ $hit -eq 0 ] && reachedClean=$((reachedClean + 1))
  echo "$line"
done
echo "sim_suite seed $seed${plant[1]:+ plant ${plant[1]}}: $total scenes, goal reached $reached, collision-free $clean, reached and collision-free $reachedClean"
