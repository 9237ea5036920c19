/* mps2_an386.ld: the Arm MPS2 board with the AN386 FPGA image (Cortex-M4
 * with FPU), as QEMU's mps2-an386 models it (same map as AN385, ARM
 * Application Note AN385/AN386 "memory map"):
 *   0x00000000-0x003FFFFF  ZBT SSRAM1, 4 MB: code (reset vector at 0); here
 *                          treated as the flash of a real part (read-only
 *                          by convention: .text, .rodata, .data's image)
 *   0x20000000-0x203FFFFF  ZBT SSRAM2&3, 4 MB: data, bss, stack
 * No heap: the example has no .heap section and provides no _sbrk, so any
 * malloc pulled in would fail to link. */
ENTRY(fw_reset)

MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

/* the stack reserved for main (the analysis in docs/firmware.md needs
 * well under this) */
fw_stack_size = 32K;

SECTIONS
{
  .vectors : { KEEP(*(.vectors)) } > FLASH
  .text : {
    *(.text .text.*)
    *(.glue_7 .glue_7t .vfp11_veneer .v4_bx)
  } > FLASH
  .rodata : { *(.rodata .rodata.*) } > FLASH
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx : {
    __exidx_start = .;
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > FLASH
  . = ALIGN(4);
  fw_data_load = .;
  .data : AT(fw_data_load) {
    . = ALIGN(4);
    fw_data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    fw_data_end = .;
  } > RAM
  .bss (NOLOAD) : {
    . = ALIGN(4);
    fw_bss_start = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(4);
    fw_bss_end = .;
  } > RAM
  .stack (NOLOAD) : {
    . = ALIGN(8);
    fw_stack_bottom = .;
    . = . + fw_stack_size;
    fw_stack_top = .;
  } > RAM
  /DISCARD/ : { *(.init) *(.fini) }
}
