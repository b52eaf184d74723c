#!/usr/bin/env bash
# `namo replay` on run directories broken one file at a time (issue 14:
# `seed banana` said "DIFFERENT"): each is bad input (2) naming the file and
# line; a run whose hash.txt was edited is a replay that differs (1).
# Usage: replay_run_dirs.sh NAMO GOOD_RUN_DIR SCRATCH_DIR
set -u
namo=$1
good=$2
dir=$3
rm -rf "$dir"
mkdir -p "$dir"
fails=0
fail() { echo "FAIL: $*"; fails=1; }
# case NAME CODE STDERR_REGEX EDIT...: a copy of the good run, edited, replayed.
case_() {
  local name=$1 want=$2 re=$3
  shift 3
  rm -rf "${dir:?}/$name"
  cp -r "$good" "$dir/$name"
  rm -rf "$dir/$name/replay"
  (cd "$dir/$name" && eval "$*")
  "$namo" replay "$dir/$name" -q >"$dir/out.txt" 2>"$dir/err.txt"
  local rc=$?
  [ $rc -eq "$want" ] || fail "$name: exit $rc, expected $want ($(head -c 300 "$dir/err.txt"))"
  [ -z "$re" ] || grep -Eq -- "$re" "$dir/err.txt" || fail "$name: stderr lacks /$re/: $(head -c 300 "$dir/err.txt")"
}
case_ seed_banana 2 "^namo replay: error: .*/run.txt:1: seed: expected a decimal number below 2\^64, got 'banana'" \
  "sed -i 's/^seed .*/seed banana/' run.txt"
case_ seed_missing 2 "run.txt:no seed line" "sed -i '/^seed/d' run.txt"
case_ unknown_key 2 "run.txt:[0-9]+: unknown key 'colour'" "echo 'colour red' >> run.txt"
case_ hash_garbage 2 "hash.txt:1: expected 0x and 16 hex digits" "echo 0xnothex > hash.txt"
case_ no_hash 2 "hash.txt: cannot open" "rm hash.txt"
case_ sensor_line 2 "sensors.log:3: not a sensor record" "sed -i '3s/.*/12 x y z/' sensors.log"
case_ sensors_empty 2 "sensors.log: no sensor records" ": > sensors.log"
case_ trc_cut 2 "run.trc:[0-9]+:[0-9]+: " "sed -i '7s/\t[^\t]*$/\tbanana/' run.trc"
case_ scene_broken 2 "scene.json: line [0-9]+, column [0-9]+: malformed JSON" "echo '{' > scene.json"
case_ hash_edited 1 "" "echo 0x0123456789abcdef > hash.txt"
grep -q "DIFFERENT" "$dir/out.txt" || fail "hash_edited: no DIFFERENT verdict"
[ $fails -eq 0 ] && echo "replay_run_dirs: all cases pass"
exit $fails
