#!/usr/bin/env bash
# The limits documented in README.md and spec/scene-plan.md are the ones the
# program has: each table between its "<!-- namo limits" markers must equal
# what `namo limits` (README) and `namo limits --files` (spec) print from
# core/common/limits.hpp and the flag ranges. After changing a capacity, run
# tools/update_limits_doc.sh. Usage: limits_doc.sh NAMO (from the repository root).
set -u
namo=$1
fails=0
check() {  # FILE ARGS...
  local file=$1
  shift
  local documented expected
  documented=$(sed -n '/^<!-- namo limits/,/^<!-- end of namo limits -->/p' "$file" | sed '1d;$d')
  expected=$("$namo" limits "$@")
  if [ -z "$documented" ]; then
    echo "FAIL: $file has no <!-- namo limits --> block"
    fails=1
  elif [ "$documented" != "$expected" ]; then
    echo "FAIL: the limits table of $file is not what \`namo limits $*\` prints (run tools/update_limits_doc.sh):"
    diff <(echo "$documented") <(echo "$expected")
    fails=1
  fi
}
check README.md
check spec/scene-plan.md --files
[ $fails -eq 0 ] && echo "limits_doc: README.md and spec/scene-plan.md match namo limits"
exit $fails
