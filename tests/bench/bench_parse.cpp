// bench_parse: cost of reading the LN-200 text log (cli/ln200_log), in ns
// per line, for the rate form with shortest round-trip numbers (what
// tests/tools/gen_ln200 writes: ~18 significant digits per number).
// The log (400 Hz, 10 min = 240000 lines) is written to a temporary file
// first; the page cache then holds it, so the figure is parsing (plus
// fread from cache), not disk.  Best of 5 runs.  For comparison, the bare
// number conversion of the same text held in memory, by std::from_chars
// (what the reader uses) and by strtod (the C alternative); and a
// prototype of a leaner line loop (below).
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "ln200_log.h"

namespace {

// A prototype of a leaner line loop (for the reader's owners; not used by
// borenav): the same checks as ln200_reader::next -- blank and comment
// lines skipped, an optional '+', exactly 6 numbers, each ending at a blank
// or the line's end, finite -- but std::from_chars is called at the
// token's start and finds its end itself, instead of a character loop
// finding the token's end first; blanks are tested with a table.  Returns
// the lines read, -1 on a bad line.  Not inlined, so that
// `valgrind --tool=callgrind --toggle-collect='*lean_parse*'` counts it.
__attribute__((noinline)) long lean_parse(const std::string &all, double &sum)
{
  static const struct blanks {
    bool b[256] = {};
    blanks() { b[' '] = b['\t'] = b['\r'] = b['\v'] = b['\f'] = true; }
  } kBlank;
  auto isb = [](char c) { return kBlank.b[static_cast<unsigned char>(c)]; };
  const char *p = all.data(), *end = p + all.size();
  long lines = 0;
  while (p < end) {
    const char *e = static_cast<const char *>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
    if (!e) e = end;
    const char *q = p;
    p = e + 1;
    while (q < e && isb(*q)) ++q;
    if (q == e || *q == '#') continue;
    double v[6];
    int nv = 0;
    while (q < e) {
      if (nv == 6) return -1;  // too many numbers
      if (*q == '+' && q + 1 < e && q[1] != '+' && q[1] != '-') ++q;
      auto r = std::from_chars(q, e, v[nv]);
      if (r.ec != std::errc() || (r.ptr != e && !isb(*r.ptr)) || !std::isfinite(v[nv])) return -1;
      ++nv;
      q = r.ptr;
      while (q < e && isb(*q)) ++q;
    }
    if (nv != 6) return -1;
    bn_sample smp;
    smp.dt_s = static_cast<bn_real>(0.0025);
    for (int i = 0; i < 3; ++i) {
      smp.dtheta_b[i] = static_cast<bn_real>(v[i] * 0.0025);
      smp.dv_b[i] = static_cast<bn_real>(v[i + 3] * 0.0025);
    }
    sum += static_cast<double>(smp.dv_b[2]);
    ++lines;
  }
  return lines;
}

}  // namespace

int main(int argc, char **argv)
{
  const long n = argc > 1 ? std::atol(argv[1]) : 240000;  // lines (callgrind: fewer)
  std::FILE *f = std::tmpfile();
  if (!f) {
    std::perror("tmpfile");
    return 1;
  }
  std::string line, all;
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
    all += line;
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
  // bare conversion: 6 numbers per line, separated by one blank
  double best_fc = 1e30, best_st = 1e30;
  for (int run = 0; run < 5; ++run) {
    const char *p = all.data(), *e = p + all.size();
    auto t0 = std::chrono::steady_clock::now();
    while (p < e) {
      double v;
      auto r = std::from_chars(p, e, v);
      sum += v;
      p = r.ptr + 1;
    }
    auto t1 = std::chrono::steady_clock::now();
    char *q = &all[0];
    const char *qe = q + all.size();
    while (q < qe) {
      sum += std::strtod(q, &q);
      ++q;
    }
    auto t2 = std::chrono::steady_clock::now();
    best_fc = std::min(best_fc, std::chrono::duration<double>(t1 - t0).count());
    best_st = std::min(best_st, std::chrono::duration<double>(t2 - t1).count());
  }
  double best_lean = 1e30;
  for (int run = 0; run < 5; ++run) {
    auto t0 = std::chrono::steady_clock::now();
    const long lines = lean_parse(all, sum);
    auto t1 = std::chrono::steady_clock::now();
    if (lines != n) return 1;
    best_lean = std::min(best_lean, std::chrono::duration<double>(t1 - t0).count());
  }
  std::printf("bench_parse: %ld lines, %.1f bytes/line: %.1f ns per line (best of 5), "
              "%.1f MB/s  [checksum %.6g]\n",
              n, static_cast<double>(bytes) / static_cast<double>(n), best * 1e9 / static_cast<double>(n),
              static_cast<double>(bytes) / best / 1e6, sum);
  std::printf("bench_parse: bare conversion of the same 6 numbers per line in memory: "
              "std::from_chars %.1f ns per line, strtod %.1f ns per line\n",
              best_fc * 1e9 / static_cast<double>(n), best_st * 1e9 / static_cast<double>(n));
  std::printf("bench_parse: prototype line loop (from_chars finds the token end, blank table; "
              "same checks, in memory): %.1f ns per line\n",
              best_lean * 1e9 / static_cast<double>(n));
  return 0;
}
