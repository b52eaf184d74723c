#!/usr/bin/env bash
# One CLI case of the exit-code contract: runs a command and checks its exit
# code and what it printed.
#   expect.sh [CHECK...] CODES -- COMMAND [ARGS...]
# CODES: the accepted exit codes, e.g. 2 or 0,2. CHECKs:
#   --stderr REGEX     stderr matches the extended regex (grep -E)
#   --stdout REGEX     stdout matches it
#   --no-stdout        stdout is empty (errors go to stderr)
#   --max-stderr N     stderr is at most N bytes (echoed values are cut)
# Always: no "nan" in the result (stdout), no uncaught exception, no sanitizer
# report.
set -u
stderr_re="" stdout_re="" no_stdout=0 max_stderr=0
while [ $# -gt 0 ]; do
  case "$1" in
    --stderr) stderr_re=$2; shift 2 ;;
    --stdout) stdout_re=$2; shift 2 ;;
    --no-stdout) no_stdout=1; shift ;;
    --max-stderr) max_stderr=$2; shift 2 ;;
    *) break ;;
  esac
done
codes=$1
shift
[ "$1" = "--" ] && shift
out=$(mktemp) err=$(mktemp)
trap 'rm -f "$out" "$err"' EXIT
"$@" >"$out" 2>"$err"
rc=$?
bad=0
say() { echo "FAIL: $*"; bad=1; }
case ",$codes," in *",$rc,"*) ;; *) say "exit code $rc, expected $codes" ;; esac
if [ -n "$stderr_re" ] && ! grep -Eq -- "$stderr_re" "$err"; then say "stderr does not match: $stderr_re"; fi
if [ -n "$stdout_re" ] && ! grep -Eq -- "$stdout_re" "$out"; then say "stdout does not match: $stdout_re"; fi
if [ $no_stdout -eq 1 ] && [ -s "$out" ]; then say "stdout is not empty"; fi
if [ "$max_stderr" -gt 0 ] && [ "$(wc -c <"$err")" -gt "$max_stderr" ]; then
  say "stderr is $(wc -c <"$err") bytes, more than $max_stderr"
fi
if grep -Eqiw -- "nan|-nan" "$out"; then say "the result on stdout contains nan"; fi
if grep -Eq -- "terminate called|uncaught exception|AddressSanitizer|runtime error:" "$err"; then
  say "crash or sanitizer report"
fi
echo "command: $*"
echo "exit code: $rc"
echo "--- stdout (first 20 lines)"; head -20 "$out"
echo "--- stderr (first 20 lines)"; head -c 4000 "$err" | head -20
exit $bad
