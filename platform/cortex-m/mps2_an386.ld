/* Memory layout of the Arm MPS2 AN386 image (Cortex-M4F) as qemu-system-arm -M mps2-an386 models
 * it: 4 MiB ZBT SSRAM1 at 0x00000000 holds the vector table, code and read-only data (and the load
 * image of .data); 4 MiB ZBT SSRAM2/3 at 0x20000000 holds .data, .bss and the stack. startup.cpp
 * copies .data, zeroes .bss and runs the .preinit_array and .init_array entries. No heap. */
ENTRY(Reset_Handler)

MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  DATA (rw)  : ORIGIN = 0x20000000, LENGTH = 4M
}

/* The navigation code needs a few KiB; the rest is margin. */
sins_stack_size = 64K;

SECTIONS
{
  /* The core reads the initial stack pointer and the reset vector from address 0 (VTOR = 0). */
  .isr_vector ORIGIN(CODE) :
  {
    KEEP(*(.isr_vector))
  } > CODE

  .text :
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > CODE

  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > CODE
  .ARM.exidx :
  {
    __exidx_start = .;
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > CODE

  .preinit_array :
  {
    . = ALIGN(4);
    __preinit_array_start = .;
    KEEP(*(.preinit_array))
    __preinit_array_end = .;
  } > CODE

  .init_array :
  {
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > CODE

  /* Kept for completeness; the program never returns, so the start-up code does not run them. */
  .fini_array :
  {
    . = ALIGN(4);
    KEEP(*(SORT(.fini_array.*)))
    KEEP(*(.fini_array))
  } > CODE

  .data :
  {
    . = ALIGN(4);
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end = .;
  } > DATA AT > CODE
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    . = ALIGN(4);
    __bss_start = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > DATA

  /* Full-descending stack above .bss, 8-byte aligned as the AAPCS requires at public interfaces. */
  .stack (NOLOAD) :
  {
    . = ALIGN(8);
    . += sins_stack_size;
    . = ALIGN(8);
    __stack_top = .;
  } > DATA
}
