/* The Cortex-M7 step program on QEMU's mps2-an500 (Arm AN500 FPGA image). Memory map of QEMU's
 * hw/arm/mps2.c (`info mtree`): ZBT SSRAM1 at 0x00000000 (4 MiB, code and the vector table,
 * VTOR resets to 0) and ZBT SSRAM2/3 at 0x20000000 (4 MiB, data, bss, stack). On a real part
 * CODE is the flash and DATA the SRAM; only the two ORIGIN/LENGTH pairs change. */
MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  DATA (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

ENTRY(Reset_Handler)

/* Stack reserved at the end of DATA; the program prints how much of it a step used. */
__stack_size = 32K;

SECTIONS
{
  .vectors :
  {
    KEEP(*(.vectors))
  } > CODE

  .text :
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > CODE

  /* Unwind tables of libgcc/newlib objects (our code has none: -fno-exceptions). */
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

  .data :
  {
    . = ALIGN(8);
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(8);
    __data_end = .;
  } > DATA AT > CODE
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    . = ALIGN(8);
    __bss_start = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(8);
    __bss_end = .;
  } > DATA

  .stack (NOLOAD) :
  {
    . = ALIGN(8);
    __stack_bottom = .;
    . += __stack_size;
    __stack_top = .;
  } > DATA

  /* Destructors never run: the program ends through semihosting SYS_EXIT. */
  /DISCARD/ : { *(.fini_array*) *(.fini) }
}
