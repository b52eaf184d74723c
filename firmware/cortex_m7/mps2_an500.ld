/* MPS2 AN500 (Cortex-M7) memory map as qemu models it: code in SSRAM1 at 0,
 * data in SSRAM2/3 at 0x20000000. RAM is limited here to the firmware's
 * budget of 512 KiB (data, bss and the stack), so an image that needs more
 * fails to link. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 512K
}

STACK_SIZE = 32K;
ENTRY(Reset_Handler)

SECTIONS
{
  .text : {
    KEEP(*(.isr_vector))
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(.init_array .init_array.*))
    __init_array_end = .;
  } > FLASH

  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

  . = ALIGN(4);
  __data_load = .;
  .data : AT(__data_load) {
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM

  /* picolibc keeps thread-local storage for errno: one static block. */
  .tdata : AT(__data_load + SIZEOF(.data)) {
    __tls_base = .;
    *(.tdata .tdata.*)
  } > RAM
  .tbss (NOLOAD) : { *(.tbss .tbss.*) } > RAM
  __arm32_tls_tcb_offset = 0;

  .bss (NOLOAD) : {
    . = ALIGN(4);
    __bss_start = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > RAM

  .stack (NOLOAD) : {
    . = ALIGN(8);
    __stack_bottom = .;
    . = . + STACK_SIZE;
    __stack_top = .;
  } > RAM
}
