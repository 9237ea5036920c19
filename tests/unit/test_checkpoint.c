/*
 * test_checkpoint: a run of the whole per-sample path (bn_nav_step with the
 * filter, the detector's ZUPT/ZARU and height aiding) is interrupted at a
 * station, saved with bn_checkpoint_save, restored into a fresh instance
 * filled with garbage, and continued: at the end it must equal the
 * uninterrupted run bit for bit (the whole bn_nav, memcmp).  Oracles: the
 * uninterrupted run itself (bit equality needs no tolerance), the standard
 * CRC-32 check value 0xCBF43926 of "123456789" (ITU-T V.42 / zlib), and
 * hand-made defects (bit flips, truncation, another version / bn_real /
 * byte order / size), each refused with its documented status and reason,
 * leaving the target instance untouched.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "borenav/bn_checkpoint.h"
#include "borenav/bn_math.h"
#include "borenav/bn_nav.h"
#include "check.h"
#include "testrng.h"

#define PI 3.14159265358979323846
#define RATE 100.0
#define NS 12000 /* 120 s at 100 Hz: rest, a turn, rest */

static bn_sample samples[NS];
static unsigned char block[BN_CHECKPOINT_SIZE + 16];
static unsigned char bad[BN_CHECKPOINT_SIZE + 16];

/* LN-200-like noise and biases on a tool at rest that turns 90 deg about
 * its z axis between 60 s and 69 s (the sensed rates are approximate: only
 * the repeatability of the run matters here, not its truth). */
static void make_samples(void)
{
  const double lat0 = 51.0794278 * PI / 180.0, dt = 1.0 / RATE, g = 9.8107;
  const double arw = 0.07 * PI / 180 / 60, vrw = 0.07 / 60, we = 7.292115e-5;
  bn_test_rng r = {4242u, 0, 0.0};
  long k;
  int i;
  for (k = 0; k < NS; ++k) {
    double t = (double)k * dt, wz = (t >= 60.0 && t < 69.0) ? 10.0 * PI / 180 : 0.0;
    double w[3] = {0.0, we * cos(lat0), we * sin(lat0) + wz}, f[3] = {1e-3, -2e-3, g};
    samples[k].dt_s = (bn_real)dt;
    for (i = 0; i < 3; ++i) {
      samples[k].dtheta_b[i] = (bn_real)((w[i] + 3e-6) * dt + arw * sqrt(dt) * bn_test_randn(&r));
      samples[k].dv_b[i] = (bn_real)(f[i] * dt + vrw * sqrt(dt) * bn_test_randn(&r));
    }
  }
}

static int init_nav(bn_nav *nav)
{
  bn_nav_cfg cfg = bn_nav_cfg_default((bn_real)RATE);
  bn_nav_state x0;
  bn_real v0[3] = {BN_R(0.0), BN_R(0.0), BN_R(0.0)};
  bn_nav_state_set(&x0, BN_R(0.0), BN_R(0.0), BN_R(1106.6), v0, BN_R(0.0), BN_R(0.0), BN_R(0.0));
  bn_nav_state_set_position(&x0, 51.0794278 * PI / 180.0, -114.132858 * PI / 180.0, 1106.6);
  return bn_nav_init(nav, &cfg, &x0) == BN_OK;
}

/* samples [from, to) through nav, height aided at 1 Hz */
static int run(bn_nav *nav, long from, long to)
{
  long k;
  for (k = from; k < to; ++k) {
    if (bn_nav_step(nav, &samples[k]) != BN_OK) return 0;
    if ((k + 1) % 100 == 0) (void)bn_nav_aid_height(nav, 1106.6, BN_R(0.01));
  }
  return 1;
}

static void expect_refused(const char *label, const unsigned char *buf, size_t len,
                           bn_status want_st, unsigned want_why)
{
  static bn_nav target;
  static bn_nav before;
  unsigned why = 999u;
  bn_status st;
  char msg[160];
  memset(&target, 0x5A, sizeof target);
  before = target;
  st = bn_checkpoint_restore(&target, buf, len, &why);
  snprintf(msg, sizeof msg, "%s: status %d (want %d), reason %u (want %u)", label, (int)st,
           (int)want_st, why, want_why);
  check_true(msg, st == want_st && why == want_why);
  snprintf(msg, sizeof msg, "%s: the target instance is untouched", label);
  check_true(msg, memcmp(&target, &before, sizeof target) == 0);
}

int main(void)
{
  static bn_nav base, ref, part, restored, saved_copy;
  const long cut = 6550; /* 65.5 s: in the middle of the turn, between predictions */
  const long cut2 = 9000; /* 90 s: at rest, right after a prediction epoch */
  unsigned why = 999u;
  size_t i;
  char msg[160];

  check_true("CRC-32 check value of \"123456789\" is 0xCBF43926",
             bn_checkpoint_crc32(0u, "123456789", 9u) == 0xCBF43926u);
  check_true("CRC-32 continues across calls",
             bn_checkpoint_crc32(bn_checkpoint_crc32(0u, "1234", 4u), "56789", 5u) == 0xCBF43926u);
  printf("BN_CHECKPOINT_SIZE = %u bytes (sizeof(bn_nav) = %u, bn_real %u bytes)\n",
         (unsigned)BN_CHECKPOINT_SIZE, (unsigned)sizeof(bn_nav), (unsigned)sizeof(bn_real));

  make_samples();
  /* Both runs start from ONE init: bn_nav_init copies the cfg structs, and
   * their padding bytes (indeterminate in C) would differ between two inits
   * although no member does; after that, no step writes padding. */
  check_true("init", init_nav(&base));
  memcpy(&ref, &base, sizeof base);
  memcpy(&part, &base, sizeof base);
  check_true("reference run (uninterrupted)", run(&ref, 0, NS));
  check_true("the reference run applied ZUPTs and height aids",
             ref.n_zupt > 100u && ref.n_height == NS / 100);

  /* interrupted twice: saved, power lost (garbage), restored, continued */
  check_true("run to the first cut", run(&part, 0, cut));
  check_true("save rejects a short buffer", bn_checkpoint_save(&part, block, BN_CHECKPOINT_SIZE - 1) == BN_E_ARG);
  check_true("save", bn_checkpoint_save(&part, block, sizeof block) == BN_OK);
  memcpy(&saved_copy, &part, sizeof part);
  memset(&part, 0xA5, sizeof part);
  memset(&restored, 0xC3, sizeof restored);
  check_true("restore into a fresh instance", bn_checkpoint_restore(&restored, block, BN_CHECKPOINT_SIZE, &why) == BN_OK && why == BN_CKPT_OK);
  check_true("the restored instance is the saved one byte for byte",
             memcmp(&restored, &saved_copy, sizeof saved_copy) == 0);
  check_true("run to the second cut", run(&restored, cut, cut2));
  check_true("save again", bn_checkpoint_save(&restored, block, sizeof block) == BN_OK);
  memset(&restored, 0x3C, sizeof restored);
  check_true("restore again", bn_checkpoint_restore(&restored, block, sizeof block, NULL) == BN_OK);
  check_true("run to the end", run(&restored, cut2, NS));
  check_true("restored run equals the uninterrupted run bit for bit (whole bn_nav)",
             memcmp(&restored, &ref, sizeof ref) == 0);
  {
    bn_nav_solution a, b;
    bn_nav_get_solution(&ref, &a);
    bn_nav_get_solution(&restored, &b);
    check_near("end latitude, restored - uninterrupted (rad)", b.lat_rad - a.lat_rad, 0.0, 0.0, 0.0);
    check_near("end height, restored - uninterrupted (m)", b.h_m - a.h_m, 0.0, 0.0, 0.0);
    check_near("end vN, restored - uninterrupted (m/s)", (double)(b.v_l[1] - a.v_l[1]), 0.0, 0.0, 0.0);
    check_near("end q0, restored - uninterrupted", (double)(b.q_b2l[0] - a.q_b2l[0]), 0.0, 0.0, 0.0);
  }
  /* without the restore, continuing a fresh instance from the cut differs:
   * the test can fail */
  {
    static bn_nav fresh;
    init_nav(&fresh);
    run(&fresh, cut2, NS);
    check_true("control: a fresh instance continued from the cut does NOT match (state)",
               memcmp(&fresh.mech.x, &ref.mech.x, sizeof ref.mech.x) != 0);
  }

  /* refusals: every defect is caught before the target is written */
  check_true("check accepts the saved block", bn_checkpoint_check(block, BN_CHECKPOINT_SIZE, &why) == BN_OK);
  expect_refused("NULL block", NULL, BN_CHECKPOINT_SIZE, BN_E_ARG, BN_CKPT_OK);
  expect_refused("truncated to the header", block, BN_CHECKPOINT_HEADER_SIZE - 1, BN_E_ARG, BN_CKPT_TRUNCATED);
  expect_refused("truncated by one byte", block, BN_CHECKPOINT_SIZE - 1, BN_E_ARG, BN_CKPT_TRUNCATED);
  memcpy(bad, block, BN_CHECKPOINT_SIZE);
  bad[0] ^= 0x01u;
  expect_refused("wrong magic", bad, BN_CHECKPOINT_SIZE, BN_E_RANGE, BN_CKPT_MAGIC);
  memcpy(bad, block, BN_CHECKPOINT_SIZE);
  bad[4] = (unsigned char)(BN_CHECKPOINT_VERSION + 1u);
  expect_refused("another format version", bad, BN_CHECKPOINT_SIZE, BN_E_RANGE, BN_CKPT_VERSION);
  memcpy(bad, block, BN_CHECKPOINT_SIZE);
  bad[6] = (unsigned char)(sizeof(bn_real) == 4 ? 8 : 4);
  expect_refused("another bn_real", bad, BN_CHECKPOINT_SIZE, BN_E_RANGE, BN_CKPT_REAL);
  memcpy(bad, block, BN_CHECKPOINT_SIZE);
  bad[7] = (unsigned char)(3 - bad[7]);
  expect_refused("another byte order", bad, BN_CHECKPOINT_SIZE, BN_E_RANGE, BN_CKPT_ENDIAN);
  memcpy(bad, block, BN_CHECKPOINT_SIZE);
  bad[8] ^= 0x04u;
  expect_refused("another payload size", bad, BN_CHECKPOINT_SIZE, BN_E_RANGE, BN_CKPT_SIZE);
  memcpy(bad, block, BN_CHECKPOINT_SIZE);
  bad[13] ^= 0x10u;
  expect_refused("another layout signature", bad, BN_CHECKPOINT_SIZE, BN_E_RANGE, BN_CKPT_LAYOUT);
  memcpy(bad, block, BN_CHECKPOINT_SIZE);
  bad[BN_CHECKPOINT_SIZE - 1] ^= 0x80u;
  expect_refused("corrupted CRC field", bad, BN_CHECKPOINT_SIZE, BN_E_STATE, BN_CKPT_CRC);
  /* single-bit flips spread over the payload (every 61st bit; CRC-32 detects
   * every single-bit error, so each must be refused as corrupted) */
  {
    size_t nbits = 8u * (BN_CHECKPOINT_SIZE - 4u - BN_CHECKPOINT_HEADER_SIZE), caught = 0, tried = 0;
    for (i = 0; i < nbits; i += 61u) {
      size_t byte = BN_CHECKPOINT_HEADER_SIZE + i / 8u;
      memcpy(bad, block, BN_CHECKPOINT_SIZE);
      bad[byte] ^= (unsigned char)(1u << (i % 8u));
      ++tried;
      if (bn_checkpoint_check(bad, BN_CHECKPOINT_SIZE, &why) == BN_E_STATE && why == BN_CKPT_CRC)
        ++caught;
    }
    snprintf(msg, sizeof msg, "payload bit flips refused as corrupted: %u of %u",
             (unsigned)caught, (unsigned)tried);
    check_true(msg, caught == tried && tried > 100u);
  }
  /* a burst: 4 bytes zeroed (a torn write) */
  memcpy(bad, block, BN_CHECKPOINT_SIZE);
  memset(bad + BN_CHECKPOINT_SIZE / 2, 0, 4);
  if (memcmp(bad, block, BN_CHECKPOINT_SIZE) != 0)
    expect_refused("torn write (4 bytes zeroed)", bad, BN_CHECKPOINT_SIZE, BN_E_STATE, BN_CKPT_CRC);
  check_true("restore refuses a NULL instance",
             bn_checkpoint_restore(NULL, block, BN_CHECKPOINT_SIZE, &why) == BN_E_ARG);
  return check_failures();
}
