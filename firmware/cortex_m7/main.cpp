// Firmware image for Cortex-M7: the self test and the built-in run
// (firmware/image_main.hpp), output over semihosting, exit status 0 on
// success. Also reports the stack's high-water mark (the planner's deepest
// calls need far more stack than the loop; the budget is mps2_an500.ld's
// STACK_SIZE).
#include <cstddef>
#include <cstdint>
#include <cstdio>

#include "firmware/image_main.hpp"

extern "C" std::uint32_t __stack_bottom;  // mps2_an500.ld
extern "C" std::uint32_t __stack_top;

namespace {

// Static instances: the firmware owns no heap. Sizes: the map file
// (build/<dir>/bin/namo_firmware.map) and tools/size_report.sh; the linker
// script's 512 KiB RAM region refuses an image that needs more.
namo::sim_host::EmbeddedBuiltinRunStorage g_storage;

constexpr std::uint32_t kStackPaint = 0x5AC4C0DEu;

// Fills the unused stack below this frame (leaving 256 B for the call) with
// a pattern; stackUsed() finds the lowest word that was overwritten.
__attribute__((noinline)) void paintStack() {
  volatile std::uint32_t* p = &__stack_bottom;
  const auto* const sp = static_cast<const std::uint32_t*>(__builtin_frame_address(0)) - 64;
  while (const_cast<const std::uint32_t*>(p) < sp) *p++ = kStackPaint;
}

std::size_t stackUsed() {
  const volatile std::uint32_t* p = &__stack_bottom;
  while (const_cast<const std::uint32_t*>(p) < &__stack_top && *p == kStackPaint) ++p;
  return static_cast<std::size_t>(reinterpret_cast<const char*>(&__stack_top) -
                                  reinterpret_cast<const char*>(const_cast<const std::uint32_t*>(p)));
}

}  // namespace

extern "C" int main() {
  paintStack();
  const int status = namo::firmware::runImage(g_storage, nullptr);
  const std::size_t stackSize = static_cast<std::size_t>(reinterpret_cast<const char*>(&__stack_top) -
                                                         reinterpret_cast<const char*>(&__stack_bottom));
  std::printf("stack used=%zu of %zu bytes\n", stackUsed(), stackSize);
  return status;
}
