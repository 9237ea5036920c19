/*
 * main.c: the bare-metal Cortex-M4F integration example (docs/firmware.md).
 * Runs fw_run() (the per-sample loop over the embedded log) on mps2-an386
 * under QEMU and writes its lines through semihosting, plus the
 * measurement lines:
 *   K ticks loops    SysTick ticks of a calibration loop of 2*loops
 *                    instructions (checks the instructions-per-tick scale)
 *   O min            the cost of an empty timed interval (instructions)
 *   D name per_call  a soft-double routine's cost (instructions per call)
 *   H bytes          stack high-water mark of the whole run (painted stack)
 * Timing: with `-icount shift=0` QEMU's virtual clock advances 1 ns per
 * instruction; SysTick on the processor clock (25 MHz on this board) then
 * ticks every 40 instructions.  fw_insn() returns 40 x the ticks so far, so
 * one reading is exact to 40 instructions; the per-call means over
 * hundreds of calls are much finer.
 */
#include <stdint.h>
#include <string.h>

#include "borenav/bn_earth.h"
#include "fw_fmt.h"
#include "fw_run.h"
#include "semihost.h"

#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)
#define FW_INSN_PER_TICK 40u /* 1 ns per instruction / (1 / 25 MHz) */
#define FW_PAINT 0xCDCDCDCDu

extern uint32_t fw_stack_bottom, fw_stack_top;

static uint32_t fw_last, fw_ticks;

static uint32_t fw_insn(void *ctx)
{
  uint32_t v = SYST_CVR;
  (void)ctx;
  fw_ticks += (fw_last - v) & 0x00FFFFFFu; /* SysTick counts down, 24 bits */
  fw_last = v;
  return fw_ticks * FW_INSN_PER_TICK;
}

static void fw_print(void *ctx, const char *s)
{
  (void)ctx;
  semihost_write0(s);
  semihost_write0("\n");
}

static void fw_kv(const char *tag, const char *name, uint32_t v)
{
  fw_line l;
  fw_clear(&l);
  fw_s(&l, tag);
  fw_s(&l, " ");
  if (name) {
    fw_s(&l, name);
    fw_s(&l, " ");
  }
  fw_u(&l, v);
  fw_print(0, l.b);
}

static volatile double vd_a = 1.2345678901234, vd_b = 3.1415926535897;
static volatile float vf_a = 1.2345678f;

/* instructions per call of a soft-double operation: the timed loop minus the
 * same loop with a plain copy */
#define FW_DBENCH(name, stmt)                                        \
  do {                                                               \
    uint32_t b0, b1, base;                                           \
    int j;                                                           \
    b0 = fw_insn(0);                                                 \
    for (j = 0; j < 256; ++j) vd_a = vd_b;                           \
    b1 = fw_insn(0);                                                 \
    base = b1 - b0;                                                  \
    b0 = fw_insn(0);                                                 \
    for (j = 0; j < 256; ++j) stmt;                                  \
    b1 = fw_insn(0);                                                 \
    fw_kv("D", name, ((b1 - b0) - base + 128u) / 256u);              \
  } while (0)

int main(void)
{
  fw_io io;
  uint32_t *p, *sp, t0, t1, omin = 0xFFFFFFFFu;
  int fail, i;

  /* paint the stack below the current frame, to measure its high water */
  sp = (uint32_t *)__builtin_frame_address(0) - 64;
  for (p = &fw_stack_bottom; p < sp; ++p) *p = FW_PAINT;

  SYST_RVR = 0x00FFFFFFu;
  SYST_CVR = 0u;
  SYST_CSR = 0x5u; /* enable, processor clock, no interrupt */
  fw_last = SYST_CVR;

  semihost_write0("borenav firmware example (mps2-an386, Cortex-M4F, float core)\n");
  {
    /* 2 x 100000 instructions: subs + bne per iteration */
    uint32_t n = 100000u;
    t0 = fw_insn(0);
    __asm__ volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(n));
    t1 = fw_insn(0);
    fw_kv("K", "200000", (t1 - t0) / FW_INSN_PER_TICK);
  }
  for (i = 0; i < 64; ++i) {
    t0 = fw_insn(0);
    t1 = fw_insn(0);
    if (t1 - t0 < omin) omin = t1 - t0;
  }
  fw_kv("O", 0, omin);
  FW_DBENCH("__aeabi_dadd", vd_a = vd_a + vd_b);
  FW_DBENCH("__aeabi_dmul", vd_a = vd_a * vd_b);
  FW_DBENCH("__aeabi_ddiv", vd_a = vd_b / vd_a);
  FW_DBENCH("__aeabi_f2d", vd_a = (double)vf_a);
  FW_DBENCH("__aeabi_d2f", vf_a = (float)vd_b);
  {
    /* the Earth model evaluation the per-sample path makes twice per sample
     * (mechanization, filter sums), with its double-to-float conversions */
    static volatile float vlat = 0.8915f, vh = 1106.6f;
    bn_earth_local el;
    const bn_real v[3] = {0.0f, 0.0f, 0.0f};
    uint32_t b0, b1;
    int j;
    b0 = fw_insn(0);
    for (j = 0; j < 256; ++j) bn_earth_local_eval(bn_earth_wgs84(), vlat, vh, v, &el);
    b1 = fw_insn(0);
    fw_kv("D", "bn_earth_local_eval", (b1 - b0 + 128u) / 256u);
  }

  io.now = fw_insn;
  io.line = fw_print;
  io.ctx = 0;
  fail = fw_run(&io);

  for (p = &fw_stack_bottom; p < &fw_stack_top && *p == FW_PAINT; ++p) {
  }
  fw_kv("H", 0, (uint32_t)((uintptr_t)&fw_stack_top - (uintptr_t)p));
  semihost_write0(fail ? "FAILED\n" : "PASSED\n");
  return fail;
}
