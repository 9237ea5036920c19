// csv_out.cpp: see csv_out.h.
#include "csv_out.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace bn {

namespace {

const double kPow10[18] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,
                           1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17};

const char kDigits2[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// the general path: std::to_chars, then "-0.00" -> "0.00" (table_writer)
char *format_slow(char *p, double x, int decimals)
{
  char tmp[64];
  auto r = std::to_chars(tmp, tmp + sizeof tmp, x, std::chars_format::fixed, decimals);
  std::size_t len;
  if (r.ec != std::errc()) {
    len = static_cast<std::size_t>(std::snprintf(tmp, sizeof tmp, "%.*f", decimals, x));
    if (len >= sizeof tmp) len = sizeof tmp - 1;
  } else {
    len = static_cast<std::size_t>(r.ptr - tmp);
  }
  const char *s = tmp;
  // "-0.000": a negative that rounds to zero loses its sign.  tmp is not
  // NUL-terminated after to_chars, so the test stays within len (strspn
  // read past it: valgrind, unit.test_csv_out)
  bool neg_zero = len > 0 && s[0] == '-';
  for (std::size_t i = 1; neg_zero && i < len; ++i) neg_zero = s[i] == '0' || s[i] == '.';
  if (neg_zero) {
    ++s;
    --len;
  }
  std::memcpy(p, s, len);
  return p + len;
}

}  // namespace

char *format_fixed(char *p, double x, int decimals)
{
  if (x == 0.0) x = 0.0;  // no "-0.000"
  if (decimals < 0 || decimals > 17 || !std::isfinite(x)) return format_slow(p, x, decimals);
  const double ax = std::fabs(x);
  const double y = ax * kPow10[decimals];
  if (!(y < 9007199254740992.0)) return format_slow(p, x, decimals);  // 2^53
  const double fl = std::floor(y);
  const double fr = y - fl;  // exact
  // |y - |x| 10^d| <= y 2^-53; two of those from 1/2 decides the rounding
  if (std::fabs(fr - 0.5) <= y * 2.3e-16) return format_slow(p, x, decimals);
  std::uint64_t n = static_cast<std::uint64_t>(fl) + (fr > 0.5 ? 1u : 0u);
  if (x < 0.0 && n != 0u) *p++ = '-';
  char digits[24];  // least significant first, two at a time
  int nd = 0;
  while (n >= 100u) {
    const unsigned r = static_cast<unsigned>(n % 100u);
    n /= 100u;
    digits[nd++] = kDigits2[2 * r + 1];
    digits[nd++] = kDigits2[2 * r];
  }
  if (n >= 10u) {
    digits[nd++] = kDigits2[2 * n + 1];
    digits[nd++] = kDigits2[2 * n];
  } else {
    digits[nd++] = static_cast<char>('0' + n);
  }
  while (nd <= decimals) digits[nd++] = '0';  // at least one digit before the point
  for (int i = nd - 1; i >= 0; --i) {
    *p++ = digits[i];
    if (i == decimals && decimals > 0) *p++ = '.';
  }
  return p;
}

csv_writer::csv_writer(std::FILE *f, std::vector<column> cols)
    : f_(f), tw_(f, std::move(cols)), buf_(tw_.cols().size() * 66 + 2)
{
}

void csv_writer::row(const double *v)
{
  const std::vector<column> &cols = tw_.cols();
  char *p = buf_.data();
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (i) *p++ = ',';
    p = format_fixed(p, v[i], cols[i].decimals);
  }
  *p++ = '\n';
  std::fwrite(buf_.data(), 1, static_cast<std::size_t>(p - buf_.data()), f_);
}

}  // namespace bn
