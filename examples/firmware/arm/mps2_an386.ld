/* SPDX-License-Identifier: MIT */
/* Linker script of the pathctl firmware example for QEMU's mps2-an386
 * (Cortex-M4F): code in SSRAM1 at 0x00000000 (the board's boot memory),
 * data, bss and stack in SSRAM2/3 at 0x20000000. No heap section: nothing
 * in the image may allocate. */
ENTRY(reset_handler)

MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 1M
  RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 1M
}

STACK_SIZE = 16K;

SECTIONS
{
  .text :
  {
    KEEP(*(.vectors))
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(.init_array .init_array.*))
    __init_array_end = .;
    . = ALIGN(4);
  } > CODE

  /* Exception-index table: only newlib's "cannot unwind" markers; no
   unwinder or personality routine is linked (checked with nm by the test). */
  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > CODE

  __data_load = LOADADDR(.data);
  .data : AT(ADDR(.ARM.exidx) + SIZEOF(.ARM.exidx))
  {
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM

  .bss (NOLOAD) :
  {
    __bss_start = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(8);
    __bss_end = .;
  } > RAM

  .stack (NOLOAD) :
  {
    . = ALIGN(8);
    __stack_bottom = .;
    . = . + STACK_SIZE;
    __stack_top = .;
  } > RAM
}
