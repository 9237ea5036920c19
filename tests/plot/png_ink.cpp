// png_ink: is a PNG (a headless-Chromium screenshot of a borenav plot)
// blank?  Counts "ink" pixels (any channel below 200 of 255: text, axes,
// lines) and "colour" pixels (channels differing by more than 60: the data
// series, bands and ellipses, which are coloured; axes and text are grey).
//   png_ink FILE.png [--min-ink FRACTION] [--min-colour FRACTION]
// prints the counts and exits 0 when both fractions are reached, 1 when not,
// 2 when the file is not a PNG this reader handles (8-bit grey, RGB, grey +
// alpha or RGBA, not interlaced: what Chromium writes).
//
// Test-only; decoding PNG needs inflate, from zlib (Debian zlib1g-dev; the
// reason is written in docs/cli.md, "Plot test").  The PNG format itself
// (chunks, filters) is read here from the specification (RFC 2083 / W3C PNG).
#include <zlib.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

unsigned long be32(const unsigned char *p)
{
  return (static_cast<unsigned long>(p[0]) << 24) | (static_cast<unsigned long>(p[1]) << 16) |
         (static_cast<unsigned long>(p[2]) << 8) | static_cast<unsigned long>(p[3]);
}

int paeth(int a, int b, int c)
{
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

int fail(const char *path, const char *why)
{
  std::fprintf(stderr, "png_ink: %s: %s\n", path, why);
  return 2;
}

}  // namespace

int main(int argc, char **argv)
{
  if (argc < 2) {
    std::fprintf(stderr, "usage: png_ink FILE.png [--min-ink F] [--min-colour F]\n");
    return 2;
  }
  const char *path = argv[1];
  double min_ink = 0.005, min_colour = 0.0005;
  for (int i = 2; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--min-ink")) min_ink = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--min-colour")) min_colour = std::atof(argv[i + 1]);
    else return fail(path, "unknown option");
  }
  std::FILE *f = std::fopen(path, "rb");
  if (!f) return fail(path, "cannot open");
  std::vector<unsigned char> d;
  unsigned char buf[65536];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) d.insert(d.end(), buf, buf + n);
  std::fclose(f);
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (d.size() < 8 || std::memcmp(d.data(), sig, 8) != 0) return fail(path, "not a PNG");

  unsigned long w = 0, h = 0;
  int depth = 0, ctype = -1, interlace = 0;
  std::vector<unsigned char> z;
  for (std::size_t p = 8; p + 12 <= d.size();) {
    const unsigned long len = be32(&d[p]);
    if (p + 12 + len > d.size()) return fail(path, "truncated chunk");
    const std::string type(reinterpret_cast<const char *>(&d[p + 4]), 4);
    const unsigned char *c = &d[p + 8];
    if (type == "IHDR" && len >= 13) {
      w = be32(c);
      h = be32(c + 4);
      depth = c[8];
      ctype = c[9];
      interlace = c[12];
    } else if (type == "IDAT") {
      z.insert(z.end(), c, c + len);
    } else if (type == "IEND") {
      break;
    }
    p += 12 + len;
  }
  int ch = ctype == 0 ? 1 : ctype == 2 ? 3 : ctype == 4 ? 2 : ctype == 6 ? 4 : 0;
  if (depth != 8 || ch == 0 || interlace != 0 || w == 0 || h == 0 || w > 20000 || h > 20000)
    return fail(path, "not an 8-bit, non-interlaced grey/RGB/RGBA PNG");
  const std::size_t stride = static_cast<std::size_t>(w) * static_cast<std::size_t>(ch);
  std::vector<unsigned char> raw(static_cast<std::size_t>(h) * (stride + 1));
  uLongf rawlen = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &rawlen, z.data(), static_cast<uLong>(z.size())) != Z_OK ||
      rawlen != raw.size())
    return fail(path, "bad image data (inflate)");

  // undo the per-row filters (PNG specification, section 9)
  std::vector<unsigned char> img(static_cast<std::size_t>(h) * stride);
  for (std::size_t y = 0; y < h; ++y) {
    const unsigned char *src = &raw[y * (stride + 1)];
    unsigned char *row = &img[y * stride];
    const unsigned char *up = y ? &img[(y - 1) * stride] : nullptr;
    for (std::size_t x = 0; x < stride; ++x) {
      const int a = x >= static_cast<std::size_t>(ch) ? row[x - static_cast<std::size_t>(ch)] : 0;
      const int b = up ? up[x] : 0;
      const int c = (up && x >= static_cast<std::size_t>(ch)) ? up[x - static_cast<std::size_t>(ch)] : 0;
      int v = src[1 + x];
      switch (src[0]) {
        case 0: break;
        case 1: v += a; break;
        case 2: v += b; break;
        case 3: v += (a + b) / 2; break;
        case 4: v += paeth(a, b, c); break;
        default: return fail(path, "bad filter type");
      }
      row[x] = static_cast<unsigned char>(v & 0xff);
    }
  }
  unsigned long ink = 0, colour = 0;
  for (std::size_t i = 0; i < img.size(); i += static_cast<std::size_t>(ch)) {
    int r = img[i], g = r, b = r;
    if (ch >= 3) {
      g = img[i + 1];
      b = img[i + 2];
    }
    if (r < 200 || g < 200 || b < 200) ++ink;
    int mx = r > g ? (r > b ? r : b) : (g > b ? g : b);
    int mn = r < g ? (r < b ? r : b) : (g < b ? g : b);
    if (mx - mn > 60) ++colour;
  }
  const double total = static_cast<double>(w) * static_cast<double>(h);
  const double fi = ink / total, fc = colour / total;
  std::printf("%s: %lux%lu, ink %lu px (%.4f, need %.4f), colour %lu px (%.4f, need %.4f)\n",
              path, w, h, ink, fi, min_ink, colour, fc, min_colour);
  return (fi >= min_ink && fc >= min_colour) ? 0 : 1;
}
