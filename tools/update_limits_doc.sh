#!/usr/bin/env bash
# Rewrites the limits tables of README.md (`namo limits`) and
# spec/scene-plan.md (`namo limits --files`) between their
# "<!-- namo limits" markers from the built program, so the documented
# capacities are those of core/common/limits.hpp. tests/cli/limits_doc.sh
# fails when they differ. Usage: tools/update_limits_doc.sh [NAMO]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
namo=${1:-$root/build/host/bin/namo}
[ -x "$namo" ] || { echo "update_limits_doc: no $namo (build the host preset first)" >&2; exit 2; }
replace() {  # FILE ARGS...: the block in FILE becomes `namo limits ARGS`
  local file=$1
  shift
  local table
  table=$("$namo" limits "$@")
  TABLE="$table" /usr/bin/python3 - "$file" <<'PY'
import os, re, sys
path = sys.argv[1]
text = open(path).read()
pattern = re.compile(r"(<!-- namo limits[^\n]*-->\n)(?:.*?\n)?(<!-- end of namo limits -->)", re.S)
if not pattern.search(text):
    sys.exit(path + ": no <!-- namo limits ... --> block")
open(path, "w").write(pattern.sub(lambda m: m.group(1) + os.environ["TABLE"] + "\n" + m.group(2), text, count=1))
PY
  echo "updated $file"
}
replace "$root/README.md"
replace "$root/spec/scene-plan.md" --files
