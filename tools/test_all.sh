#!/usr/bin/env bash
# The project's whole test run (the README's test command and .ci/run):
#   1. installs what it needs (tools/setup.sh all)
#   2. host Release build + every host test (unit, golden, checker oracle, heap guard)
#   3. host ASan + UBSan build + its tests
#   4. aarch64 cross build + its unit tests under qemu-aarch64
#   5. Cortex-M7 firmware image + its run under qemu-system-arm
#   6. size report of every firmware image
#   7. every libFuzzer harness for 30 s (clang, ASan + UBSan; fails on a crash)
# Exits non-zero when any stage fails; the last line counts the stages.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
jobs=${NAMO_JOBS:-$(nproc)}
passed=0
failed=0
failures=()
stage() {
  local name=$1
  shift
  echo "=== $name"
  local t0=$SECONDS
  if "$@"; then
    passed=$((passed + 1))
    echo "=== $name: ok ($((SECONDS - t0)) s)"
  else
    failed=$((failed + 1))
    failures+=("$name")
    echo "=== $name: FAILED ($((SECONDS - t0)) s)"
  fi
}

build_and_test() {
  local preset=$1
  cmake --preset "$preset" >/dev/null &&
    cmake --build --preset "$preset" -j "$jobs" &&
    ctest --preset "$preset" -j "$jobs"
}

cortex_m7() {
  cmake --preset cortex-m7 >/dev/null && cmake --build --preset cortex-m7 -j "$jobs" || return 1
  timeout 120 qemu-system-arm -M mps2-an500 -nographic -monitor none -serial none \
    -semihosting-config enable=on,target=native -kernel build/cortex-m7/bin/namo_firmware.elf
  local rc=$?
  echo "cortex-m7 firmware exit status: $rc"
  return $rc
}

stage setup tools/setup.sh all
stage host build_and_test host
stage host-asan build_and_test host-asan
stage aarch64 build_and_test aarch64
stage cortex-m7 cortex_m7
stage size-report tools/size_report.sh
stage fuzz env NAMO_JOBS="$jobs" tools/fuzz/run_fuzzers.sh "${NAMO_FUZZ_SECONDS:-30}"

if [ $failed -gt 0 ]; then echo "failed stages: ${failures[*]}"; fi
echo "test_all: $passed passed, $failed failed"
[ $failed -eq 0 ]
