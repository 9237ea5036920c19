/**
 * @file bn_checkpoint.h
 * @brief Checkpoint and restore of the whole navigation instance (bn_nav)
 *        as a fixed-size, versioned, checksummed byte block.
 *
 * Downhole power drops when the mud pumps stop, which is exactly at the
 * survey stations: the firmware saves a checkpoint there (to FRAM / flash)
 * and restores it when power returns, so the run continues as if it had
 * never been interrupted (bit for bit: tests/unit/test_checkpoint.c).
 *
 * @par Block layout (docs/formats.md, "Checkpoint block")
 *   offset  size  field
 *   0       4     magic 0x4B434E42 ("BNCK" as bytes 'B','N','C','K')
 *   4       2     format version (BN_CHECKPOINT_VERSION)
 *   6       1     sizeof(bn_real): 4 (float build) or 8 (double build)
 *   7       1     byte order of the payload: 1 little-endian, 2 big-endian
 *   8       4     payload size = sizeof(bn_nav) of the writing build
 *   12      4     layout signature: CRC-32 of the sizes and offsets of
 *                 bn_nav's members (changes when the struct does)
 *   16      n     payload: the bytes of the bn_nav instance
 *   16 + n  4     CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320,
 *                 init and final xor 0xFFFFFFFF) of bytes [0, 16 + n)
 * Header integers and the CRC are stored little-endian whatever the CPU;
 * the payload is the instance's memory image, so a block is meant to be
 * restored by the same build of the firmware (the header fields refuse one
 * from a build with another bn_real, struct layout or byte order).
 * Pointers: the one pointer pair in bn_nav, bn_ekf's prediction hook
 * (hook, hook_ctx; NULL unless a caller sets it), is saved as its value,
 * valid after a restore in the same program image; set it again after a
 * restore if it points to per-run data.  A member that points into caller
 * buffers (a future filter history) must be saved by its owner.
 *
 * All functions are reentrant, use no heap and no stdio.
 */
#ifndef BORENAV_BN_CHECKPOINT_H
#define BORENAV_BN_CHECKPOINT_H

#include <stddef.h>

#include "bn_config.h"
#include "bn_nav.h"

#ifdef __cplusplus
extern "C" {
#endif

#define BN_CHECKPOINT_MAGIC 0x4B434E42u   /**< "BNCK" read as a little-endian u32 */
#define BN_CHECKPOINT_VERSION 5u          /**< bump when the format changes (2: bn_nav holds a bn_guard; 3: bn_ekf holds the low-passed f_l; 4: bn_zupt holds the sums of its noise about a line, bn_nav the attitude-loss state; 5: bn_ekf and bn_nav hold the rows' velocity for F) */
#define BN_CHECKPOINT_HEADER_SIZE 16u     /**< bytes before the payload */
/** Bytes of a checkpoint block for this build (compile-time constant). */
#define BN_CHECKPOINT_SIZE (BN_CHECKPOINT_HEADER_SIZE + sizeof(bn_nav) + 4u)

/** Why a block was refused (bn_checkpoint_restore's @p why). */
enum {
  BN_CKPT_OK = 0,        /**< accepted */
  BN_CKPT_TRUNCATED = 1, /**< shorter than its header or than BN_CHECKPOINT_SIZE */
  BN_CKPT_MAGIC = 2,     /**< not a checkpoint block */
  BN_CKPT_VERSION = 3,   /**< another format version */
  BN_CKPT_REAL = 4,      /**< written by a build with another bn_real */
  BN_CKPT_ENDIAN = 5,    /**< written on a CPU of the other byte order */
  BN_CKPT_SIZE = 6,      /**< payload size differs from sizeof(bn_nav) */
  BN_CKPT_LAYOUT = 7,    /**< layout signature differs (another bn_nav layout) */
  BN_CKPT_CRC = 8        /**< checksum mismatch: the block is corrupted */
};

/**
 * CRC-32 (IEEE 802.3 / zlib): reflected polynomial 0xEDB88320, computed
 * four bits at a time with a 16-entry table that each call derives from the
 * polynomial on its stack (no constant table, no mutable global).
 * @param crc  0 to start, or the previous result to continue
 * @return the CRC of the bytes so far; bn_checkpoint_crc32(0, "123456789", 9)
 *         is 0xCBF43926 (the standard check value).
 */
uint32_t bn_checkpoint_crc32(uint32_t crc, const void *data, size_t len);

/**
 * Serialise the whole instance into buf.
 * @param[in]  n    an initialised bn_nav
 * @param[out] buf  at least BN_CHECKPOINT_SIZE bytes, any alignment
 * @param[in]  cap  size of buf (bytes)
 * @return BN_OK; BN_E_ARG for NULL or cap < BN_CHECKPOINT_SIZE (buf untouched).
 */
bn_status bn_checkpoint_save(const bn_nav *n, void *buf, size_t cap);

/**
 * Check a block without restoring it.
 * @param[out] why  BN_CKPT_* reason (may be NULL)
 * @return BN_OK; BN_E_ARG for NULL or a truncated block (why =
 *         BN_CKPT_TRUNCATED); BN_E_RANGE for a block of another format or
 *         build (MAGIC, VERSION, REAL, ENDIAN, SIZE, LAYOUT); BN_E_STATE for a
 *         corrupted block (CRC).
 */
bn_status bn_checkpoint_check(const void *buf, size_t len, unsigned *why);

/**
 * Restore an instance from a block made by bn_checkpoint_save(): n becomes
 * bit for bit the instance that was saved.  The block is checked first
 * (bn_checkpoint_check); if it is refused, n is not touched.
 * @return as bn_checkpoint_check(); BN_E_ARG also for n == NULL.
 */
bn_status bn_checkpoint_restore(bn_nav *n, const void *buf, size_t len, unsigned *why);

#ifdef __cplusplus
}
#endif
#endif /* BORENAV_BN_CHECKPOINT_H */
