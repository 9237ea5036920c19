/* bn_checkpoint: the bn_nav instance as a checksummed block (see bn_checkpoint.h). */
#include "borenav/bn_checkpoint.h"

#include <stddef.h>

uint32_t bn_checkpoint_crc32(uint32_t crc, const void *data, size_t len)
{
  const unsigned char *p = (const unsigned char *)data;
  uint32_t t[16];
  size_t i;
  int k, b;
  /* the CRC of each 4-bit value, from the polynomial (4 shift steps each):
   * then two table steps per byte instead of eight bit steps */
  for (k = 0; k < 16; ++k) {
    uint32_t c = (uint32_t)k;
    for (b = 0; b < 4; ++b) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    t[k] = c;
  }
  crc = ~crc;
  for (i = 0; i < len; ++i) {
    crc ^= (uint32_t)p[i];
    crc = (crc >> 4) ^ t[crc & 0xFu];
    crc = (crc >> 4) ^ t[crc & 0xFu];
  }
  return ~crc;
}

static void bn_put32(unsigned char *p, uint32_t v)
{
  p[0] = (unsigned char)(v & 0xFFu);
  p[1] = (unsigned char)((v >> 8) & 0xFFu);
  p[2] = (unsigned char)((v >> 16) & 0xFFu);
  p[3] = (unsigned char)((v >> 24) & 0xFFu);
}

static uint32_t bn_get32(const unsigned char *p)
{
  return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

/* 1 on a little-endian CPU, 2 on a big-endian one. */
static unsigned char bn_byte_order(void)
{
  const uint32_t one = 1u;
  return (unsigned char)(*(const unsigned char *)&one == 1u ? 1u : 2u);
}

/* CRC-32 of the sizes and offsets that define bn_nav's memory image: a
 * block from a build whose struct differs (a member added or moved, another
 * BN_EKF_NMAX) is refused even if sizeof happens to match. */
static uint32_t bn_layout_signature(void)
{
  const uint32_t d[] = {
    (uint32_t)sizeof(bn_nav), (uint32_t)sizeof(bn_real), (uint32_t)BN_EKF_NMAX,
    (uint32_t)sizeof(bn_nav_cfg), (uint32_t)sizeof(bn_mech), (uint32_t)sizeof(bn_ekf),
    (uint32_t)sizeof(bn_zupt), (uint32_t)sizeof(bn_nav_state), (uint32_t)sizeof(bn_ekf_innov),
    (uint32_t)offsetof(bn_nav, mech), (uint32_t)offsetof(bn_nav, ekf),
    (uint32_t)offsetof(bn_nav, zupt), (uint32_t)offsetof(bn_nav, since_predict),
    (uint32_t)offsetof(bn_nav, w_sum), (uint32_t)offsetof(bn_nav, flags),
    (uint32_t)offsetof(bn_nav, last_zupt), (uint32_t)offsetof(bn_nav, n_samples),
    (uint32_t)offsetof(bn_mech, x), (uint32_t)offsetof(bn_mech, n_steps),
    (uint32_t)offsetof(bn_ekf, P), (uint32_t)offsetof(bn_ekf, acc),
    (uint32_t)offsetof(bn_ekf, b_a_mps2), (uint32_t)offsetof(bn_ekf, n_predict),
    (uint32_t)offsetof(bn_zupt, T), (uint32_t)offsetof(bn_zupt, mode),
    (uint32_t)sizeof(bn_guard), (uint32_t)offsetof(bn_nav, guard),
    (uint32_t)offsetof(bn_guard, win), (uint32_t)offsetof(bn_guard, n_samples)};
  unsigned char b[4];
  uint32_t crc = 0u;
  size_t i;
  for (i = 0; i < sizeof d / sizeof d[0]; ++i) {
    bn_put32(b, d[i]);
    crc = bn_checkpoint_crc32(crc, b, 4u);
  }
  return crc;
}

bn_status bn_checkpoint_save(const bn_nav *n, void *buf, size_t cap)
{
  unsigned char *p = (unsigned char *)buf;
  const unsigned char *src = (const unsigned char *)n;
  size_t i;
  if (!n || !buf || cap < BN_CHECKPOINT_SIZE) return BN_E_ARG;
  bn_put32(p, BN_CHECKPOINT_MAGIC);
  p[4] = (unsigned char)(BN_CHECKPOINT_VERSION & 0xFFu);
  p[5] = (unsigned char)((BN_CHECKPOINT_VERSION >> 8) & 0xFFu);
  p[6] = (unsigned char)sizeof(bn_real);
  p[7] = bn_byte_order();
  bn_put32(p + 8, (uint32_t)sizeof(bn_nav));
  bn_put32(p + 12, bn_layout_signature());
  for (i = 0; i < sizeof(bn_nav); ++i) p[BN_CHECKPOINT_HEADER_SIZE + i] = src[i];
  bn_put32(p + BN_CHECKPOINT_HEADER_SIZE + sizeof(bn_nav),
           bn_checkpoint_crc32(0u, p, BN_CHECKPOINT_HEADER_SIZE + sizeof(bn_nav)));
  return BN_OK;
}

static bn_status bn_refuse(unsigned *why, unsigned reason, bn_status st)
{
  if (why) *why = reason;
  return st;
}

bn_status bn_checkpoint_check(const void *buf, size_t len, unsigned *why)
{
  const unsigned char *p = (const unsigned char *)buf;
  if (why) *why = BN_CKPT_OK;
  if (!buf) return BN_E_ARG;
  if (len < BN_CHECKPOINT_HEADER_SIZE) return bn_refuse(why, BN_CKPT_TRUNCATED, BN_E_ARG);
  if (bn_get32(p) != BN_CHECKPOINT_MAGIC) return bn_refuse(why, BN_CKPT_MAGIC, BN_E_RANGE);
  if (((unsigned)p[4] | ((unsigned)p[5] << 8)) != BN_CHECKPOINT_VERSION)
    return bn_refuse(why, BN_CKPT_VERSION, BN_E_RANGE);
  if (p[6] != sizeof(bn_real)) return bn_refuse(why, BN_CKPT_REAL, BN_E_RANGE);
  if (p[7] != bn_byte_order()) return bn_refuse(why, BN_CKPT_ENDIAN, BN_E_RANGE);
  if (bn_get32(p + 8) != (uint32_t)sizeof(bn_nav)) return bn_refuse(why, BN_CKPT_SIZE, BN_E_RANGE);
  if (bn_get32(p + 12) != bn_layout_signature()) return bn_refuse(why, BN_CKPT_LAYOUT, BN_E_RANGE);
  if (len < BN_CHECKPOINT_SIZE) return bn_refuse(why, BN_CKPT_TRUNCATED, BN_E_ARG);
  if (bn_get32(p + BN_CHECKPOINT_HEADER_SIZE + sizeof(bn_nav)) !=
      bn_checkpoint_crc32(0u, p, BN_CHECKPOINT_HEADER_SIZE + sizeof(bn_nav)))
    return bn_refuse(why, BN_CKPT_CRC, BN_E_STATE);
  return BN_OK;
}

bn_status bn_checkpoint_restore(bn_nav *n, const void *buf, size_t len, unsigned *why)
{
  const unsigned char *p = (const unsigned char *)buf;
  unsigned char *dst = (unsigned char *)n;
  size_t i;
  bn_status st;
  if (!n) return bn_refuse(why, BN_CKPT_OK, BN_E_ARG);
  st = bn_checkpoint_check(buf, len, why);
  if (st != BN_OK) return st;
  for (i = 0; i < sizeof(bn_nav); ++i) dst[i] = p[BN_CHECKPOINT_HEADER_SIZE + i];
  return BN_OK;
}
