/* fw_run.h: the integration example's computation, shared by the
 * Cortex-M4F firmware (main.c, under QEMU) and its host twin (fw_host.c),
 * so that both run exactly the same calls on the same log. */
#ifndef BN_FW_RUN_H
#define BN_FW_RUN_H
#include <stdint.h>

typedef struct {
  /* a running instruction (or cycle) count; NULL on the host: costs print 0 */
  uint32_t (*now)(void *ctx);
  /* one output line (no newline) */
  void (*line)(void *ctx, const char *s);
  void *ctx;
} fw_io;

/* Run the log; returns the number of failed internal checks (0 = good). */
int fw_run(const fw_io *io);

#endif
