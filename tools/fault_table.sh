#!/usr/bin/env bash
# Faults in simulation: runs `namo sim` with every fault on every scene for
# seeds 1..N and prints one table row per scene and fault: how many runs
# reached the goal, how many were collision-free, how the others stopped
# (status: count), and how many run directories lack a file a run writes.
# Figures, not pass/fail. The plant is kinematic unless --plant says
# otherwise (588 physics runs would take hours; --fault heavy is not
# modelled in physics).
# Usage: tools/fault_table.sh [--seeds N] [--bin PATH] [--plant NAME] [--faults "slip bump ..."] [SCENE.json ...]
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seeds=12
bin="$root/build/host/bin/namo"
plant=(--plant kinematic)
faults=(slip occlude swap heavy grip-slip regrip bump)
while [ $# -gt 0 ]; do
  case "$1" in
    --seeds) seeds=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --plant) plant=(--plant "$2"); shift 2 ;;
    --faults) read -r -a faults <<<"$2"; shift 2 ;;
    *) break ;;
  esac
done
scenes=("$@")
if [ ${#scenes[@]} -eq 0 ]; then
  for n in figure1_chair figure4_table_chair gen_000_m01 gen_003_m02 gen_005_m03 gen_010_m05 trap_avoidlist; do
    scenes+=("$root/data/scenes/$n.scene.json")
  done
fi
[ -x "$bin" ] || { echo "fault_table: no $bin (build the host preset first)" >&2; exit 2; }
files=(scene.json run.txt plan.json run.trc events.log events.csv walks.csv sensors.log trajectory.csv joints.csv
       truth.csv hash.txt result.txt)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "| scene | fault | goal reached | collision-free | other stops | exit codes | files missing |"
echo "|---|---|---|---|---|---|---|"
for s in "${scenes[@]}"; do
  name=$(basename "$s" .scene.json)
  for f in "${faults[@]}"; do
    reached=0 clean=0 missing=0
    declare -A stops=() codes=()
    for seed in $(seq 1 "$seeds"); do
      dir="$out/$name.$f.$seed"
      "$bin" sim "$s" "${plant[@]}" --seed "$seed" --fault "$f" --no-pictures -q -o "$dir" >"$dir.log" 2>&1
      code=$?
      codes[$code]=$(( ${codes[$code]:-0} + 1 ))
      line=$(grep ": goal " "$dir.log" | tail -1)
      case "$line" in *": goal reached"*) reached=$((reached + 1)) ;; *)
        st=$(sed -n 's/.*goal NOT reached (\([^,]*\),.*/\1/p' <<<"$line"); st=${st:-no result}
        stops[$st]=$(( ${stops[$st]:-0} + 1 )) ;;
      esac
      case "$line" in *"collisions robot 0 object 0 ticks"*) clean=$((clean + 1)) ;; esac
      for file in "${files[@]}"; do [ -e "$dir/$file" ] || { missing=$((missing + 1)); break; }; done
      rm -rf "$dir" "$dir.log"
    done
    other=""
    for k in "${!stops[@]}"; do other+="${other:+, }$k: ${stops[$k]}"; done
    exits=""
    for k in $(printf '%s\n' "${!codes[@]}" | sort -n); do exits+="${exits:+, }$k: ${codes[$k]}"; done
    echo "| $name | $f | $reached/$seeds | $clean/$seeds | ${other:--} | $exits | $missing |"
    unset stops codes
  done
done
