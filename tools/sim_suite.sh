#!/usr/bin/env bash
# Simulates every scene of data/scenes (or those given) end to end with
# `namo sim` and prints one table row per scene from its result.txt: the
# status, goal reached, no fall, collision-free, the exit code, and the run's
# figures (smallest ZMP margin to the support polygon, RMS ZMP error, largest
# torso tilt, the worst moved object's distance from its planned placement,
# execution time); then a tally. Figures, not pass/fail.
# Usage: tools/sim_suite.sh [--seed N] [--plant kinematic|mujoco] [--bin PATH] [--keep DIR] [SCENE.json ...]
# (--plant passes through to namo sim; its default otherwise; --keep leaves
# each run's directory in DIR, to see what a fall touched, say)
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seed=1
plant=()
bin="$root/build/host/bin/namo"
keep=""
while [ $# -gt 0 ]; do
  case "$1" in
    --seed) seed=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --plant) plant=(--plant "$2"); shift 2 ;;
    --keep) keep=$2; shift 2 ;;
    *) break ;;
  esac
done
scenes=("$@")
[ ${#scenes[@]} -eq 0 ] && scenes=("$root"/data/scenes/*.scene.json)
[ -x "$bin" ] || { echo "sim_suite: no $bin (build the host preset first)" >&2; exit 2; }
if [ -n "$keep" ]; then
  out=$keep
  mkdir -p "$out" || exit 2
else
  out=$(mktemp -d)
  trap 'rm -rf "$out"' EXIT
fi
total=0 reached=0 clean=0 standing=0 success=0
stops=""
echo "| scene | status | goal | no fall | collision-free | exit | ZMP margin min [m] | ZMP RMS error [m] | tilt max [deg] | object vs plan, worst [m] | execution [s] |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
for s in "${scenes[@]}"; do
  name=$(basename "$s" .scene.json)
  timeout 600 "$bin" sim "$s" --seed "$seed" "${plant[@]}" --no-pictures -q -o "$out/$name" >"$out/$name.out" 2>&1
  rc=$?
  total=$((total + 1))
  result="$out/$name/result.txt"
  if [ ! -f "$result" ]; then
    why=$(grep -m1 "error" "$out/$name.out" | cut -c1-80)
    [ $rc -eq 124 ] && why="killed after 600 s"
    echo "| $name | no run directory: ${why:-?} | - | - | - | $rc | - | - | - | - | - |"
    stops="$stops no_run_directory"
    continue
  fi
  # result.txt's lines (README, "namo sim writes"): the first is the result,
  # then the ZMP, tilt and object lines.
  row=$(awk '
    NR == 1 {
      status = $0; sub(/^[^(]*\(/, "", status); sub(/,.*/, "", status)
      goal = index($0, ": goal reached") > 0 ? "yes" : "no"
      fall = index($0, "; fell at ") > 0 ? "no" : "yes"
      clean = index($0, "collisions robot 0 object 0 ticks") > 0 ? "yes" : "no"
      exec = $0; sub(/.*execution /, "", exec); sub(/ s;.*/, "", exec)
    }
    /^zmp over / {
      m = $0; sub(/.*support polygon /, "", m); sub(/ m .*/, "", m)
      r = $0; sub(/.*vs reference /, "", r); sub(/ m.*/, "", r)
    }
    /^torso tilt: largest / { t = $4 }
    /^object .* final pose: / {
      e = $0; sub(/.*; error /, "", e); sub(/ m .*/, "", e)
      if (worst == "" || e + 0 > worst + 0) worst = e
    }
    END {
      printf "%s|%s|%s|%s|%s|%s|%s|%s|%s\n", status, goal, fall, clean, (m == "" ? "-" : m), (r == "" ? "-" : r),
             (t == "" ? "-" : t), (worst == "" ? "-" : worst), exec
    }' "$result")
  IFS='|' read -r status goal fall cleanrun margin rms tilt worst exec <<<"$row"
  echo "| $name | $status | $goal | $fall | $cleanrun | $rc | $margin | $rms | $tilt | $worst | $exec |"
  [ "$goal" = yes ] && reached=$((reached + 1))
  [ "$fall" = yes ] && standing=$((standing + 1))
  [ "$cleanrun" = yes ] && clean=$((clean + 1))
  if [ "$goal" = yes ] && [ "$fall" = yes ] && [ "$cleanrun" = yes ]; then
    success=$((success + 1))
  elif [ "$goal" = yes ]; then
    stops="$stops reached_with_collision"
  else
    stops="$stops $status"
  fi
done
echo
echo "sim_suite seed $seed${plant[1]:+ plant ${plant[1]}}: $total scenes, goal reached $reached, no fall $standing, collision-free $clean, reached with no fall and collision-free $success"
if [ -n "$stops" ]; then
  echo "the others: $(tr ' ' '\n' <<<"$stops" | sed '/^$/d' | sort | uniq -c | awk '{printf "%s%s %d", (NR > 1 ? ", " : ""), $2, $1}')"
fi
