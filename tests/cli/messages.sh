#!/usr/bin/env bash
# Messages of `namo` (issue 14, "Crash" and "Messages"): a 1 MB id or flag
# value is echoed cut to a readable length; a non-UTF-8 --name is refused
# naming the flag; a non-UTF-8 byte in an SVG id never aborts the JSON
# writer (exit 0 with valid JSON, or 2 with a reason).
# Usage: messages.sh NAMO SCRATCH_DIR (run from the repository root).
set -u
namo=$1
dir=$2
rm -rf "$dir"
mkdir -p "$dir"
fails=0
fail() { echo "FAIL: $*"; fails=1; }

echo "--- a 1 MB object id is cut in the message"
/usr/bin/python3 -c 'import sys; t = open(sys.argv[1]).read(); open(sys.argv[2], "w").write(t.replace("\"chair\"", "\"" + "a" * 1048576 + "\""))' \
  data/scenes/figure1_chair.scene.json "$dir/long_id.scene.json"
"$namo" plan "$dir/long_id.scene.json" >"$dir/out.txt" 2>"$dir/err.txt"
rc=$?
[ $rc -eq 2 ] || fail "long id: exit $rc, expected 2"
grep -Eq "^namo plan: error: .*objects\[2\]\.id: 'a+\.\.\. \(1048576 bytes\)' is longer than 31 characters" "$dir/err.txt" ||
  fail "long id: message not cut: $(head -c 300 "$dir/err.txt")"
[ "$(wc -c <"$dir/err.txt")" -le 300 ] || fail "long id: $(wc -c <"$dir/err.txt") bytes of message"

echo "--- a 100 kB flag value is cut in the message"
value=$(head -c 100000 /dev/zero | tr '\0' 9)
"$namo" plan data/scenes/figure1_chair.scene.json --budget "$value" >"$dir/out.txt" 2>"$dir/err.txt"
rc=$?
[ $rc -eq 2 ] || fail "long flag: exit $rc, expected 2"
grep -q "^namo plan: error: --budget" "$dir/err.txt" || fail "long flag: $(head -c 300 "$dir/err.txt")"
[ "$(wc -c <"$dir/err.txt")" -le 500 ] || fail "long flag: $(wc -c <"$dir/err.txt") bytes of message"

echo "--- a non-UTF-8 --name is refused naming the flag"
"$namo" import-namosim data/namosim/minimal_stilman_2005.svg --name $'ok\xff\xfe' >"$dir/out.txt" 2>"$dir/err.txt"
rc=$?
[ $rc -eq 2 ] || fail "--name: exit $rc, expected 2"
grep -Fq "namo import-namosim: error: --name 'ok\\xff\\xfe' is not valid UTF-8" "$dir/err.txt" ||
  fail "--name: $(head -c 300 "$dir/err.txt")"
[ -s "$dir/out.txt" ] && fail "--name: something on stdout"

echo "--- a non-UTF-8 byte in an SVG id never aborts the scene writer"
sed $'s/id="movable_box"/id="box\xff\xc3"/' data/namosim/minimal_stilman_2005.svg >"$dir/bad_id.svg"
grep -q $'box\xff' "$dir/bad_id.svg" || fail "the test SVG lacks its bad byte"
"$namo" import-namosim "$dir/bad_id.svg" -q >"$dir/out.json" 2>"$dir/err.txt"
rc=$?
case $rc in
  0) /usr/bin/python3 -c 'import json, sys; json.load(open(sys.argv[1]))' "$dir/out.json" ||
       fail "SVG id: exit 0 but the output is not JSON" ;;
  2) grep -q "^namo import-namosim: error: " "$dir/err.txt" || fail "SVG id: exit 2 without a message" ;;
  *) fail "SVG id: exit $rc ($(head -c 300 "$dir/err.txt"))" ;;
esac
if grep -Eq "terminate called|type_error" "$dir/err.txt"; then fail "SVG id: the JSON writer threw"; fi

[ $fails -eq 0 ] && echo "messages: all cases pass"
exit $fails
