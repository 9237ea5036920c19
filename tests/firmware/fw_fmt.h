/* fw_fmt.h: a tiny line formatter for the firmware example (no printf:
 * the link map must show none).  Numbers are written as decimal integers or
 * as the hexadecimal bit patterns of floats and doubles (exact, and trivial
 * to parse back on the host). */
#ifndef BN_FW_FMT_H
#define BN_FW_FMT_H
#include <stdint.h>

typedef struct {
  char b[400];
  unsigned n;
} fw_line;

void fw_clear(fw_line *l);
void fw_s(fw_line *l, const char *s);           /* a string */
void fw_u(fw_line *l, uint32_t v);              /* unsigned decimal */
void fw_i(fw_line *l, int32_t v);               /* signed decimal */
void fw_x(fw_line *l, uint32_t v, int digits);  /* hexadecimal, zero padded */
void fw_f32(fw_line *l, float v);               /* " 0x" + 8 hex digits of the bits */
void fw_f64(fw_line *l, double v);              /* " 0x" + 16 hex digits of the bits */
#endif
