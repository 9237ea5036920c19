/* semihost.h: the two Arm semihosting calls the example needs, written
 * here (no newlib rdimon): SYS_WRITE0 and SYS_EXIT. */
#ifndef BN_FW_SEMIHOST_H
#define BN_FW_SEMIHOST_H
void semihost_write0(const char *s);
__attribute__((noreturn)) void semihost_exit(int failed);
#endif
