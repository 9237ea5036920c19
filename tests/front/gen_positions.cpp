// gen_positions: writes the simulated multi-position calibration session of
// six_position.h as an LN-200 text log (10 Hz rates, docs/formats.md) for
// the CLI tests of `borenav calibrate`.
//   gen_positions [--ups LIST] [--seed N] [--rotating] [--noise-free] [--error-free] -o LOG
// LIST: comma-separated body directions that point up, e.g. z,-z,x,-x,y,-y
// (the default).  --rotating writes a log that turns at 3 deg/s throughout.
// --noise-free: no white noise (the sensor errors stay); --error-free: no
// noise and no sensor errors (exact readings).
#include <charconv>
#include <cstdio>
#include <cstring>
#include <string>

#include "six_position.h"

namespace {

void put(std::string &line, double v)
{
  char tmp[40];
  auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
  line.append(tmp, r.ptr);
}

}  // namespace

int main(int argc, char **argv)
{
  sixpos::session s;
  std::string out;
  bool rotating = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--ups" && i + 1 < argc) {
      s.ups.clear();
      std::string l = argv[++i];
      std::size_t p = 0;
      while (p <= l.size()) {
        std::size_t c = l.find(',', p);
        std::string t = l.substr(p, c == std::string::npos ? std::string::npos : c - p);
        int sign = 1;
        if (!t.empty() && t[0] == '-') {
          sign = -1;
          t = t.substr(1);
        }
        if (t != "x" && t != "y" && t != "z") {
          std::fprintf(stderr, "gen_positions: bad direction '%s'\n", t.c_str());
          return 2;
        }
        std::array<int, 3> d = {0, 0, 0};
        d[t[0] - 'x'] = sign;
        s.ups.push_back(d);
        if (c == std::string::npos) break;
        p = c + 1;
      }
    } else if (a == "--seed" && i + 1 < argc) {
      s.seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (a == "--noise-free" || a == "--error-free") {
      s.sd_f = s.sd_w = 0.0;
      if (a == "--error-free")
        for (int r = 0; r < 3; ++r) {
          s.ba[r] = s.bg[r] = 0.0;
          for (int c = 0; c < 3; ++c) s.Sa[r][c] = 0.0;
        }
    } else if (a == "--rotating") {
      rotating = true;
    } else if (a == "-o" && i + 1 < argc) {
      out = argv[++i];
    } else {
      std::fprintf(stderr, "usage: gen_positions [--ups LIST] [--seed N] [--rotating] [--noise-free] "
                           "[--error-free] -o LOG\n");
      return 2;
    }
  }
  std::FILE *f = out.empty() ? stdout : std::fopen(out.c_str(), "wb");
  if (!f) return 3;
  std::fprintf(f, "# simulated multi-position calibration session (tests/front/six_position.h)\n");
  std::string line;
  if (rotating) {
    for (long k = 0; k < 6000; ++k) {
      line.clear();
      double a = 0.05 * 0.1 * static_cast<double>(k);
      const double v[6] = {0.0, 0.0, 0.05, 9.81 * std::sin(a) * 0.1, 0.0, 9.81};
      for (int j = 0; j < 6; ++j) {
        if (j) line.push_back(' ');
        put(line, v[j]);
      }
      line.push_back('\n');
      std::fputs(line.c_str(), f);
    }
  } else {
    sixpos::run(s, [&](double, double, const double *w, const double *fb) {
      line.clear();
      for (int j = 0; j < 6; ++j) {
        if (j) line.push_back(' ');
        put(line, j < 3 ? w[j] : fb[j - 3]);
      }
      line.push_back('\n');
      std::fputs(line.c_str(), f);
    });
  }
  return (out.empty() || std::fclose(f) == 0) ? 0 : 3;
}
