/* startup.c: reset and fault handlers and the vector table for the
 * Cortex-M4F of mps2-an386 (tests/firmware/mps2_an386.ld). */
#include <stdint.h>

#include "semihost.h"

extern uint32_t fw_data_load, fw_data_start, fw_data_end, fw_bss_start, fw_bss_end;
extern uint32_t fw_stack_top;
int main(void);
void fw_reset(void);
void fw_fault(void);

/* Initial SP and the first 16 system exceptions (no device interrupts). */
__attribute__((section(".vectors"), used)) static void (*const fw_vectors[16])(void) = {
    (void (*)(void))(&fw_stack_top), fw_reset, fw_fault, fw_fault, fw_fault, fw_fault,
    fw_fault, 0, 0, 0, 0, fw_fault, fw_fault, 0, fw_fault, fw_fault};

void fw_fault(void)
{
  semihost_write0("FAULT: a processor exception was taken\n");
  semihost_exit(1);
}

/* Data copy, bss clear and main, called once the FPU is on. */
__attribute__((noinline, noreturn)) static void fw_start(void)
{
  uint32_t *src = &fw_data_load, *dst = &fw_data_start;
  while (dst < &fw_data_end) *dst++ = *src++;
  for (dst = &fw_bss_start; dst < &fw_bss_end;) *dst++ = 0u;
  semihost_exit(main() == 0 ? 0 : 1);
}

__attribute__((noreturn)) void fw_reset(void)
{
  /* CPACR: full access to CP10 and CP11 (the FPU) before any FP instruction */
  *(volatile uint32_t *)0xE000ED88u |= 0xFu << 20;
  __asm__ volatile("dsb\n\tisb" ::: "memory");
  fw_start();
}
