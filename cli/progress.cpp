// progress.cpp: see progress.h.
#include "progress.h"

#include <cstdlib>
#include <cstring>

#include <sys/stat.h>
#include <unistd.h>

namespace bn {

bool progress::wanted(bool quiet)
{
  if (quiet) return false;
  const char *env = std::getenv("BORENAV_PROGRESS");
  if (env && !std::strcmp(env, "0")) return false;
  if (env && !std::strcmp(env, "1")) return true;
  return isatty(STDERR_FILENO) == 1;
}

progress::progress(const char *name, std::FILE *in, const char *unit, bool quiet)
    : name_(name), unit_(unit), in_(in)
{
  on_ = wanted(quiet);
  if (!on_) return;
  struct stat st;
  if (in_ && fstat(fileno(in_), &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0)
    size_ = static_cast<long long>(st.st_size);
  t0_ = last_ = std::chrono::steady_clock::now();
}

progress::~progress() = default;

void progress::maybe_draw(long done)
{
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(250)) return;
  last_ = now;
  draw(done, false);
}

void progress::draw(long done, bool final)
{
  const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  char pct[32] = "";
  if (size_ > 0) {
    double f = 1.0;
    if (!final) {
      const long pos = in_ ? std::ftell(in_) : -1;
      f = pos >= 0 ? static_cast<double>(pos) / static_cast<double>(size_) : -1.0;
    }
    if (f >= 0) std::snprintf(pct, sizeof pct, "%5.1f %%, ", 100.0 * (f > 1 ? 1.0 : f));
  }
  const double rate = el > 0 ? static_cast<double>(done) / el : 0.0;
  char r[32];
  if (rate >= 1e6) std::snprintf(r, sizeof r, "%.2f M ", rate / 1e6);
  else if (rate >= 1e3) std::snprintf(r, sizeof r, "%.1f k ", rate / 1e3);
  else std::snprintf(r, sizeof r, "%.0f ", rate);  // "1.2 k samples/s"
  const long s = static_cast<long>(el);
  // "\r" first and last: the line is redrawn in place, and a message printed
  // during the run (a warning) starts at the left margin
  std::fprintf(stderr, "\r%s: %s%ld %s, %s%s/s, %ld:%02ld elapsed\033[K%s", name_.c_str(), pct, done,
               unit_.c_str(), r, unit_.c_str(), s / 60, s % 60, final ? "\n" : "\r");
}

void progress::finish(long done)
{
  if (!on_) return;
  draw(done, true);
  on_ = false;
}

}  // namespace bn
