// test_csv_out: the fast CSV writer (cli/csv_out) writes exactly the bytes
// of table_writer (cli/table_io, std::to_chars: correctly rounded), the
// oracle, on values chosen to be hard: exact and near ties at every
// decimal count, negative values that round to zero, huge, tiny, NaN and
// infinite values, and 2 million random values over 28 decades.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "check.h"
#include "csv_out.h"
#include "table_io.h"

namespace {

std::string slurp(std::FILE *f)
{
  std::string s;
  char b[4096];
  std::rewind(f);
  std::size_t n;
  while ((n = std::fread(b, 1, sizeof b, f)) > 0) s.append(b, n);
  return s;
}

// writes the same rows with both writers; returns the number of rows that differ
long compare(const std::vector<bn::column> &cols, const std::vector<double> &vals, bool print)
{
  std::FILE *fa = std::tmpfile(), *fb = std::tmpfile();
  if (!fa || !fb) return 1;
  bn::table_writer ta(fa, cols);
  bn::csv_writer tb(fb, cols);
  ta.header();
  tb.header();
  const std::size_t nc = cols.size();
  for (std::size_t i = 0; i + nc <= vals.size(); i += nc) {
    ta.row(&vals[i]);
    tb.row(&vals[i]);
  }
  std::string a = slurp(fa), b = slurp(fb);
  std::fclose(fa);
  std::fclose(fb);
  long bad = 0;
  std::size_t pa = 0, pb = 0;
  while (pa < a.size() || pb < b.size()) {
    std::size_t ea = a.find('\n', pa), eb = b.find('\n', pb);
    std::string la = a.substr(pa, ea - pa), lb = b.substr(pb, eb - pb);
    if (la != lb) {
      if (print && bad < 10) std::printf("  differ:\n    table_writer %s\n    csv_writer   %s\n", la.c_str(), lb.c_str());
      ++bad;
    }
    if (ea == std::string::npos || eb == std::string::npos) {
      if ((ea == std::string::npos) != (eb == std::string::npos)) ++bad;
      break;
    }
    pa = ea + 1;
    pb = eb + 1;
  }
  return bad;
}

}  // namespace

int main()
{
  // one column per decimal count 0..12, plus 17 and 20 (the slow path)
  std::vector<bn::column> cols;
  std::vector<int> dec;
  for (int d = 0; d <= 12; ++d) dec.push_back(d);
  dec.push_back(17);
  dec.push_back(20);
  for (int d : dec) cols.push_back({"c" + std::to_string(d), d});
  const std::size_t nc = cols.size();

  std::vector<double> vals;
  auto add_all = [&](double x) {
    for (std::size_t c = 0; c < nc; ++c) vals.push_back(x);
  };
  // special values
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double x : {0.0, -0.0, 1.0, -1.0, 0.5, -0.5, 1.5, 2.5, -2.5, 0.125, -0.125, 0.0625,
                   1e-300, -1e-300, 4e-4, -4e-4, -0.0049999, -0.005, 0.005, 9.9999995,
                   -9.9999995, 1e15, -1e15, 9.007199254740991e15, 9.007199254740993e15, 1e16,
                   1e22, 1e300, -1e300, inf, -inf, nan, 51.0794278, -114.132858, 1106.6,
                   359.99999999, 2.0000000, -1.5, 30.0})
    add_all(x);
  // exact binary ties k/2^j at every decimal count, and their neighbours
  for (int d = 0; d <= 12; ++d)
    for (int k = -40; k <= 40; ++k) {
      double t = (k + 0.5) / std::pow(10.0, d);
      add_all(t);
      add_all(std::nextafter(t, inf));
      add_all(std::nextafter(t, -inf));
    }
  for (int j = 1; j <= 20; ++j)
    for (int k = 1; k < 64; k += 2) add_all(std::ldexp(static_cast<double>(k), -j));
  const long special = compare(cols, vals, true);
  check_true("special values: csv_writer bytes == table_writer bytes", special == 0);

  // random values over 28 decades, both signs
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> expo(-12.0, 16.0), mant(1.0, 10.0);
  vals.clear();
  for (long i = 0; i < 2000000 / static_cast<long>(nc); ++i)
    for (std::size_t c = 0; c < nc; ++c) {
      double x = mant(rng) * std::pow(10.0, std::floor(expo(rng)));
      if (rng() & 1u) x = -x;
      vals.push_back(x);
    }
  const long random = compare(cols, vals, true);
  check_true("2e6 random values: csv_writer bytes == table_writer bytes", random == 0);
  return check_failures();
}
