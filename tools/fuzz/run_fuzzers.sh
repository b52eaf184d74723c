#!/usr/bin/env bash
# Builds every libFuzzer harness of tools/fuzz (clang, ASan + UBSan, in
# build/fuzz) and runs each for SECONDS (default 30) on its seed corpus
# tests/fuzz_corpus/NAME, one after the other. Exits non-zero when any
# harness finds a crash, a sanitizer report, a leak, a timeout (10 s per
# input) or an out-of-memory; the reproducer is kept in
# build/fuzz/findings/NAME/ (add it to the corpus once fixed). New inputs go
# to build/fuzz/work/NAME, not into the committed corpus. The last line of
# each run is libFuzzer's "#N DONE cov: ... ft: ... corp: ..." summary.
# Usage: tools/fuzz/run_fuzzers.sh [SECONDS] [NAME...]   (NAME: trc, scene, ...)
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
seconds=${1:-30}
shift || true
names=("$@")
[ ${#names[@]} -eq 0 ] && names=(trc scene plan urdf obj namosim run_dir)
build=build/fuzz
jobs=${NAMO_JOBS:-$(nproc)}
if [ ! -f $build/build.ninja ]; then
  cmake -S tools/fuzz -B $build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ >/dev/null || exit 1
fi
targets=()
for n in "${names[@]}"; do targets+=("${n}_fuzz"); done
cmake --build $build -j "$jobs" --target "${targets[@]}" || exit 1
failed=()
for n in "${names[@]}"; do
  work=$build/work/$n
  findings=$build/findings/$n
  mkdir -p "$work" "$findings"
  echo "--- ${n}_fuzz: ${seconds} s"
  log=$build/work/$n.log
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    $build/bin/${n}_fuzz -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$findings/" "$work" "tests/fuzz_corpus/$n" >"$log" 2>&1
  rc=$?
  grep -E "^#[0-9]+[[:space:]]+DONE|^Done [0-9]+ runs|^stat::number_of_executed_units" "$log"
  if [ $rc -ne 0 ]; then
    failed+=("$n")
    echo "${n}_fuzz FAILED (exit $rc): reproducer in $findings/; last lines of $log:"
    tail -40 "$log"
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: failures in ${failed[*]}"
  exit 1
fi
echo "fuzz: ${#names[@]} harnesses, ${seconds} s each, no crash"
