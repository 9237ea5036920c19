/* semihost.c: Arm semihosting (Arm "Semihosting for AArch32 and AArch64",
 * v2.0): operation number in r0, parameter in r1, BKPT 0xAB on M-profile. */
#include "semihost.h"

static int semihost_call(int op, const void *arg)
{
  register int r0 __asm__("r0") = op;
  register const void *r1 __asm__("r1") = arg;
  __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

void semihost_write0(const char *s) { (void)semihost_call(0x04, s); /* SYS_WRITE0 */ }

void semihost_exit(int failed)
{
  /* SYS_EXIT with ADP_Stopped_ApplicationExit (QEMU exits 0) or
   * ADP_Stopped_RunTimeErrorUnknown (QEMU exits 1) */
  (void)semihost_call(0x18, (const void *)(failed ? 0x20023 : 0x20026));
  for (;;) {
  }
}
