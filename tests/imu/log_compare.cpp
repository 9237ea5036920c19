// log_compare: two LN-200 text logs, line by line (comments skipped), every
// gyro column within GYRO_TOL and every accelerometer column within
// ACCEL_TOL (a leading t_s column, if any, within 1e-9 s).
//   log_compare GOT WANT COLUMNS(6|7) GYRO_TOL ACCEL_TOL
// Exit 0 when they agree, 1 with the first difference printed.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

static bool next_line(std::FILE *f, char *buf, int n)
{
  while (std::fgets(buf, n, f))
    if (buf[0] != '#' && buf[0] != '\n') return true;
  return false;
}

int main(int argc, char **argv)
{
  if (argc != 6) {
    std::fprintf(stderr, "usage: log_compare GOT WANT COLUMNS GYRO_TOL ACCEL_TOL\n");
    return 2;
  }
  std::FILE *a = std::fopen(argv[1], "rb"), *b = std::fopen(argv[2], "rb");
  if (!a || !b) {
    std::fprintf(stderr, "log_compare: cannot open %s\n", a ? argv[2] : argv[1]);
    return 3;
  }
  const int nc = std::atoi(argv[3]), off = nc - 6;
  const double tg = std::atof(argv[4]), ta = std::atof(argv[5]);
  char la[512], lb[512];
  long n = 0;
  double worst[2] = {0, 0};
  while (true) {
    const bool ga = next_line(a, la, sizeof la), gb = next_line(b, lb, sizeof lb);
    if (ga != gb) {
      std::fprintf(stderr, "log_compare: different lengths after %ld lines\n", n);
      return 1;
    }
    if (!ga) break;
    ++n;
    char *pa = la, *pb = lb;
    for (int c = 0; c < nc; ++c) {
      const double x = std::strtod(pa, &pa), y = std::strtod(pb, &pb);
      const double tol = c < off ? 1e-9 : (c - off < 3 ? tg : ta);
      const double d = std::fabs(x - y);
      if (c >= off) worst[(c - off) / 3] = std::fmax(worst[(c - off) / 3], d);
      if (!(d <= tol)) {
        std::fprintf(stderr, "log_compare: line %ld column %d: %.17g vs %.17g (tol %g)\n", n,
                     c + 1, x, y, tol);
        return 1;
      }
    }
  }
  std::printf("log_compare: %ld lines agree (max |diff| gyro %.3g, accel %.3g)\n", n, worst[0],
              worst[1]);
  return 0;
}
