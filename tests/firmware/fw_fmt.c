/* fw_fmt.c: see fw_fmt.h. */
#include "fw_fmt.h"

#include <string.h>

void fw_clear(fw_line *l)
{
  l->n = 0;
  l->b[0] = '\0';
}

static void fw_c(fw_line *l, char c)
{
  if (l->n + 1 < sizeof l->b) {
    l->b[l->n++] = c;
    l->b[l->n] = '\0';
  }
}

void fw_s(fw_line *l, const char *s)
{
  while (*s) fw_c(l, *s++);
}

void fw_u(fw_line *l, uint32_t v)
{
  char t[12];
  int k = 0;
  do {
    t[k++] = (char)('0' + (int)(v % 10u));
    v /= 10u;
  } while (v);
  while (k) fw_c(l, t[--k]);
}

void fw_i(fw_line *l, int32_t v)
{
  if (v < 0) {
    fw_c(l, '-');
    fw_u(l, (uint32_t)(-(v + 1)) + 1u);
  } else {
    fw_u(l, (uint32_t)v);
  }
}

void fw_x(fw_line *l, uint32_t v, int digits)
{
  static const char hex[] = "0123456789abcdef";
  int k;
  for (k = digits - 1; k >= 0; --k) fw_c(l, hex[(v >> (4 * k)) & 0xFu]);
}

void fw_f32(fw_line *l, float v)
{
  uint32_t u;
  memcpy(&u, &v, sizeof u);
  fw_s(l, " 0x");
  fw_x(l, u, 8);
}

void fw_f64(fw_line *l, double v)
{
  uint32_t u[2];
  memcpy(u, &v, sizeof u);
  fw_s(l, " 0x");
  /* little-endian on both Cortex-M4 and x86-64: u[1] holds sign and exponent */
  fw_x(l, u[1], 8);
  fw_x(l, u[0], 8);
}
