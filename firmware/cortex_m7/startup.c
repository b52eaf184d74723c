/* Cortex-M7 startup for the MPS2 AN500 board (qemu-system-arm -M mps2-an500):
 * vector table, .data copy, .bss zero, FPU enable,
 * static constructors, main, exit through semihosting (picolibc). No heap:
 * there is no _sbrk, so any malloc fails the link. */
#include <stdint.h>
#include <stdlib.h>

extern uint32_t __data_load, __data_start, __data_end, __bss_start, __bss_end, __stack_top;
extern void (*__init_array_start[])(void);
extern void (*__init_array_end[])(void);
int main(void);

void Reset_Handler(void);
void Default_Handler(void);
void SysTick_Handler(void);

__attribute__((noreturn)) void Default_Handler(void) {
  /* An unexpected exception or fault: report failure to the host. */
  exit(125);
}

__attribute__((section(".isr_vector"), used)) void (*const g_vectors[16])(void) = {
    (void (*)(void))(&__stack_top),
    Reset_Handler,
    Default_Handler, /* NMI */
    Default_Handler, /* HardFault */
    Default_Handler, /* MemManage */
    Default_Handler, /* BusFault */
    Default_Handler, /* UsageFault */
    0, 0, 0, 0,
    Default_Handler, /* SVC */
    Default_Handler, /* DebugMon */
    0,
    Default_Handler, /* PendSV */
    SysTick_Handler, /* SysTick: counts wraps for the work counter (main.cpp) */
};

__attribute__((noreturn)) void Reset_Handler(void) {
  /* Full access to CP10/CP11 (the FPU) before any floating-point code. */
  volatile uint32_t* const cpacr = (volatile uint32_t*)0xE000ED88u;
  *cpacr |= (0xFu << 20);
  __asm volatile("dsb\n\tisb");

  uint32_t* src = &__data_load;
  for (uint32_t* dst = &__data_start; dst < &__data_end;) *dst++ = *src++;
  for (uint32_t* dst = &__bss_start; dst < &__bss_end;) *dst++ = 0u;
  for (void (**f)(void) = __init_array_start; f < __init_array_end; ++f) (*f)();

  exit(main());
}

/* C++ runtime pieces the firmware needs without libstdc++. */
__attribute__((noreturn)) void __cxa_pure_virtual(void) { exit(124); }
void* __dso_handle = 0;
