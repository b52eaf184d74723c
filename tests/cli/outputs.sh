#!/usr/bin/env bash
# Outputs of `namo` (issue 14, "Outputs"): a write that fails midway keeps
# the previous good file (plan, PNG, run directory); `sim -o` into an old run
# directory is refused without --force and replaced whole with it; a killed
# sim leaves no half-written directory; -o equal to an input is refused;
# errors writing stdout are caught; the progress line is only for terminals.
# Usage: outputs.sh NAMO SCRATCH_DIR (run from the repository root).
set -u
namo=$1
dir=$2
rm -rf "$dir"
mkdir -p "$dir"
fig1=data/scenes/figure1_chair.scene.json
fig4=data/scenes/figure4_table_chair.scene.json
fails=0
fail() { echo "FAIL: $*"; fails=1; }
# expect CODE STDERR_REGEX COMMAND...: exit code and a line of stderr.
expect() {
  local want=$1 re=$2
  shift 2
  "$@" 2>"$dir/err.txt" >"$dir/out.txt"
  local rc=$?
  [ "$rc" -eq "$want" ] || fail "exit $rc, expected $want: $* ($(head -c 300 "$dir/err.txt"))"
  [ -z "$re" ] || grep -Eq -- "$re" "$dir/err.txt" || fail "stderr lacks /$re/: $* ($(head -c 300 "$dir/err.txt"))"
}
no_temporaries() {
  local left
  left=$(find "$dir" -maxdepth 1 -name '.*.tmp-*' | head -3)
  [ -z "$left" ] || fail "temporary files left behind: $left"
}

echo "--- a plan write cut by ulimit -f keeps the previous plan"
expect 0 "" "$namo" plan "$fig1" -o "$dir/p.json" -q
cp "$dir/p.json" "$dir/p.good"
expect 2 "^namo plan: error: -o: .*p.json: write failed \(File too large\); the previous file is unchanged" \
  bash -c "ulimit -f 1; exec \"$namo\" plan $fig4 -o \"$dir/p.json\" -q"
cmp -s "$dir/p.json" "$dir/p.good" || fail "p.json changed after a failed write"
no_temporaries

echo "--- a PNG write cut by ulimit -f keeps the previous picture"
expect 0 "" "$namo" render "$fig1" -o "$dir/r.png" -q
cp "$dir/r.png" "$dir/r.good"
expect 2 "^namo render: error: -o: .*r.png: write failed \(File too large\)" \
  bash -c "ulimit -f 8; exec \"$namo\" render $fig4 -o \"$dir/r.png\" -q"
cmp -s "$dir/r.png" "$dir/r.good" || fail "r.png changed after a failed write"
no_temporaries

echo "--- a run directory cut by ulimit -f keeps the previous run"
expect 4 "" "$namo" sim "$fig1" -o "$dir/run" -q --max-time 3
[ -f "$dir/run/scene.png" ] && [ -f "$dir/run/run.txt" ] || fail "run/ lacks scene.png or run.txt"
cp "$dir/run/result.txt" "$dir/result.good"
expect 2 "^namo sim: error: could not write .*sensors.log.*was left as it was" \
  bash -c "ulimit -f 64; exec \"$namo\" sim $fig1 -o \"$dir/run\" -q --force --max-time 20 --no-pictures"
cmp -s "$dir/run/result.txt" "$dir/result.good" || fail "run/ changed after a failed run"
no_temporaries

echo "--- sim -o into an old run directory: refused, or replaced whole with --force"
expect 2 "^namo sim: error: -o: .*run: exists and is not empty \(--force replaces it" \
  "$namo" sim "$fig1" -o "$dir/run" -q --max-time 2
cmp -s "$dir/run/result.txt" "$dir/result.good" || fail "run/ changed after a refused run"
expect 4 "" "$namo" sim "$fig1" -o "$dir/run/" -q --force --no-pictures --max-time 2
[ -e "$dir/run/scene.png" ] && fail "the old scene.png survived beside the new run"
grep -q "execution 2.0 s" "$dir/run/result.txt" || fail "run/result.txt is not the new run's"
mkdir -p "$dir/mine" && touch "$dir/mine/notes.txt"
expect 2 "has no run.txt, so it is not an output of this command; not replacing it" \
  "$namo" sim "$fig1" -o "$dir/mine" -q --force --max-time 2
[ -f "$dir/mine/notes.txt" ] || fail "--force deleted an unrelated directory"
no_temporaries

echo "--- a killed sim leaves no half-written run directory"
"$namo" sim "$fig4" -o "$dir/killed" -q --no-pictures &
pid=$!
sleep 0.5
kill -KILL $pid 2>/dev/null
wait $pid 2>/dev/null
[ -e "$dir/killed" ] && fail "a killed sim left $dir/killed"
rm -rf "$dir"/.killed.tmp-*

echo "--- -o equal to an input is refused and the input kept"
cp "$fig1" "$dir/s.json"
expect 2 "^namo plan: error: -o .*: is the input scene; refusing to overwrite it" \
  "$namo" plan "$dir/s.json" -o "$dir/./s.json"
cmp -s "$dir/s.json" "$fig1" || fail "plan -o overwrote its scene"
expect 2 "is an input file; refusing to overwrite it" "$namo" render "$dir/s.json" -o "$dir/s.json"
cmp -s "$dir/s.json" "$fig1" || fail "render -o overwrote its scene"

echo "--- errors writing stdout are caught"
expect 2 "^namo plan: error: cannot write to stdout \(No space left on device\)" \
  bash -c "exec \"$namo\" plan $fig1 -q > /dev/full"
expect 2 "^namo trc: error: cannot write to stdout" bash -c "exec \"$namo\" trc data/trc/markers_walk.trc > /dev/full"

echo "--- the progress line only on a terminal"
expect 4 "" "$namo" sim "$fig1" -o "$dir/progress" --force --no-pictures --max-time 3
if grep -q $'\r' "$dir/err.txt"; then fail "a progress line went to a stderr that is not a terminal"; fi
if command -v script >/dev/null; then
  script -qec "\"$namo\" sim $fig1 -o \"$dir/progress\" --force --no-pictures --max-time 3" /dev/null \
    >"$dir/tty.txt" 2>&1
  grep -q $'\r\[namo\] t=' "$dir/tty.txt" || fail "no progress line on a terminal"
fi

[ $fails -eq 0 ] && echo "outputs: all cases pass"
exit $fails
