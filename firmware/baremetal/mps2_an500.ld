/* The Cortex-M7 step program on QEMU's mps2-an500 (Arm AN500 FPGA image). Memory map of QEMU's
 * hw/arm/mps2.c (`info mtree`): ZBT SSRAM1 at 0x00000000 (4 MiB, code and the vector table,
 * VTOR resets to 0) and ZBT SSRAM2/3 at 0x20000000 (4 MiB: stack first, then data and bss).
 * On a real part CODE is the flash and DATA the SRAM, and more than the two ORIGIN/LENGTH pairs
 * changes: the vector table (startup_m7.cpp) has only 32 device interrupt entries, so a part with
 * more interrupts needs a longer table; a table that is not at the address VTOR resets to needs
 * VTOR set by the startup code, and VTOR needs the table aligned to its size rounded up to a
 * power of two (16 + 32 entries: 64 words, 256 bytes; more interrupts, more alignment). */
MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  DATA (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

ENTRY(Reset_Handler)

/* The stack: __stack_size bytes at the start of DATA (ORIGIN(DATA) to ORIGIN(DATA) +
 * __stack_size), below .data and .bss, growing down towards ORIGIN(DATA). An overflow thus
 * leaves the RAM instead of running over .data and .bss: on a real part with nothing writable
 * below ORIGIN(DATA) the write faults (a BusFault, or a lock-up when stacking that fault fails
 * too). QEMU's mps2-an500 maps an unimplemented region below 0x20000000 (reads give zero, writes
 * are ignored), so there it does not fault; the program (main_m7.cpp) therefore also fails when
 * the painted high-water mark leaves less than a guard (1 KiB) of the reserved stack free. */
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

  /* First in DATA (see __stack_size): ORIGIN(DATA) is 8-byte aligned, as AAPCS wants the stack. */
  .stack (NOLOAD) :
  {
    . = ALIGN(8);
    __stack_bottom = .;
    . += __stack_size;
    __stack_top = .;
  } > DATA
  ASSERT(__stack_bottom == ORIGIN(DATA), "the stack must be first in DATA")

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

  /* Destructors never run: the program ends through semihosting SYS_EXIT. */
  /DISCARD/ : { *(.fini_array*) *(.fini) }
}
