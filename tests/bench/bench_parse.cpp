// bench_parse: cost of reading the LN-200 text log (cli/ln200_log), in ns
// per line, for the rate form with shortest round-trip numbers (what
// tests/tools/gen_ln200 writes: ~18 significant digits per number).
// The log (400 Hz, 10 min = 240000 lines) is written to a temporary file
// first; the page cache then holds it, so the figure is parsing (plus
// fread from cache), not disk.  Best of 5 runs.
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "ln200_log.h"

int main()
{
  const long n = 240000;
  std::FILE *f = std::tmpfile();
  if (!f) {
    std::perror("tmpfile");
    return 1;
  }
  std::string line;
  char tmp[40];
  long bytes = 0;
  for (long k = 0; k < n; ++k) {
    // a slowly turning, tilted IMU: full-length mantissas in every column
    const double t = static_cast<double>(k) / 400.0;
    const double v[6] = {1e-4 * std::sin(0.01 * t) + 7.29e-5, 0.0174 * std::cos(0.002 * t),
                         -3.1e-5 + 1e-6 * std::sin(t), 0.25 + 0.01 * std::sin(0.3 * t),
                         0.34 - 0.01 * std::cos(0.2 * t), 9.79 + 1e-4 * std::sin(t)};
    line.clear();
    for (int c = 0; c < 6; ++c) {
      auto r = std::to_chars(tmp, tmp + sizeof tmp, v[c]);
      line.append(tmp, r.ptr);
      line.push_back(c < 5 ? ' ' : '\n');
    }
    std::fwrite(line.data(), 1, line.size(), f);
    bytes += static_cast<long>(line.size());
  }
  double best = 1e30, sum = 0.0;
  for (int run = 0; run < 5; ++run) {
    std::rewind(f);
    bn::ln200_options o;
    o.rate_hz = 400.0;
    bn::ln200_reader r(f, "bench.log", o);
    bn::ln200_record rec;
    std::string err;
    long got = 0;
    auto t0 = std::chrono::steady_clock::now();
    while (r.next(rec, err) > 0) {
      sum += static_cast<double>(rec.s.dv_b[2]);
      ++got;
    }
    auto t1 = std::chrono::steady_clock::now();
    if (got != n || !err.empty()) {
      std::fprintf(stderr, "bench_parse: read %ld of %ld lines: %s\n", got, n, err.c_str());
      return 1;
    }
    best = std::min(best, std::chrono::duration<double>(t1 - t0).count());
  }
  std::fclose(f);
  std::printf("bench_parse: %ld lines, %.1f bytes/line: %.1f ns per line (best of 5), "
              "%.1f MB/s  [checksum %.6g]\n",
              n, static_cast<double>(bytes) / static_cast<double>(n), best * 1e9 / static_cast<double>(n),
              static_cast<double>(bytes) / best / 1e6, sum);
  return 0;
}
