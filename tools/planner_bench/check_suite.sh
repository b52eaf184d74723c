#!/usr/bin/env bash
# Plans every scene of the suites with `namo plan` and checks each plan with
# the core checker (`namo check`) and, when given, an independent checker
# script (e.g. namo_check.py): tools/planner_bench/check_suite.sh BUILD_DIR [CHECKER.py]
# Prints one line per scene and a summary; exit 1 if any solved plan is
# invalid or a scene named unsolvable_* is solved.
set -u
build=${1:?usage: check_suite.sh BUILD_DIR [CHECKER.py]}
checker=${2:-}
namo="$build/bin/namo"
out=$(mktemp -d)
solved=0; noplan=0; budget=0; bad=0
for scene in data/scenes/*.scene.json tests/planner/scenes/*.scene.json; do
  name=$(basename "$scene" .scene.json)
  "$namo" plan "$scene" -o "$out/$name.plan.json" -q
  rc=$?
  verdict=""
  case $rc in
    0) solved=$((solved + 1))
       core=$("$namo" check "$scene" "$out/$name.plan.json") || bad=$((bad + 1))
       verdict="$core"
       if [ -n "$checker" ]; then
         ext=$(/usr/bin/python3 "$checker" "$scene" "$out/$name.plan.json") || bad=$((bad + 1))
         verdict="$verdict | $ext"
       fi
       case $name in unsolvable_*) bad=$((bad + 1)); verdict="$verdict | SOLVED an unsolvable scene";; esac ;;
    3) noplan=$((noplan + 1)); verdict="no_plan" ;;
    4) budget=$((budget + 1)); verdict="budget exhausted" ;;
    *) bad=$((bad + 1)); verdict="exit $rc" ;;
  esac
  printf '%-32s %s\n' "$name" "$verdict"
done
echo "solved $solved, no_plan $noplan, budget exhausted $budget, failures $bad"
rm -rf "$out"
[ "$bad" -eq 0 ]
