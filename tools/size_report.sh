#!/usr/bin/env bash
# Size report (text, data, bss) of every firmware image that has been built.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
printf '%-12s %10s %10s %10s  %s\n' target text data bss image
report() {
  local target=$1 size_tool=$2 image=$3
  [ -f "$image" ] || return 0
  "$size_tool" "$image" | awk -v t="$target" -v f="${image#$root/}" \
    'NR==2 {printf "%-12s %10d %10d %10d  %s\n", t, $1, $2, $3, f}'
}
report host size "$root/build/host/bin/namo_firmware"
report aarch64 aarch64-linux-gnu-size "$root/build/aarch64/bin/namo_firmware"
report cortex-m7 arm-none-eabi-size "$root/build/cortex-m7/bin/namo_firmware.elf"
elf="$root/build/cortex-m7/bin/namo_firmware.elf"
if [ -f "$elf" ]; then
  # .bss includes the 32 KiB stack section (arm-none-eabi-size counts NOLOAD
  # sections as bss); the linker script's RAM region is the 512 KiB budget.
  ram=$(arm-none-eabi-size "$elf" | awk 'NR==2 {print $2 + $3}')
  budget=524288
  echo "cortex-m7 RAM (data + bss, 32 KiB stack included): $ram bytes of a $budget-byte budget" \
    "($((budget - ram)) bytes free)"
  if [ "$ram" -gt "$budget" ]; then
    echo "cortex-m7 over the 512 KiB budget by $((ram - budget)) bytes"
    exit 1
  fi
fi
