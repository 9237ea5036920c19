// follow_input.cpp: see follow_input.h.
#include "follow_input.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <ctime>

#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

namespace bn {

namespace {

// Set by SIGINT/SIGTERM: the only state a signal handler may touch.
volatile std::sig_atomic_t g_stop = 0;

extern "C" void on_stop_signal(int) { g_stop = 1; }

void sleep_s(double s)
{
  struct timespec ts;
  ts.tv_sec = static_cast<time_t>(s);
  ts.tv_nsec = static_cast<long>((s - static_cast<double>(ts.tv_sec)) * 1e9);
  nanosleep(&ts, nullptr);  // a signal cuts it short, which is what we want
}

}  // namespace

follow_input::follow_input(std::FILE *f, const follow_options &opt) : fd_(fileno(f)), opt_(opt)
{
  struct stat sb;
  regular_ = fstat(fd_, &sb) == 0 && S_ISREG(sb.st_mode);
  if (opt_.poll_s <= 0.0) opt_.poll_s = 0.05;
}

bool follow_input::ended_by_signal() const { return g_stop != 0; }

void follow_input::install_stop_signals()
{
  struct sigaction sa;
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a blocked read() returns with EINTR
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

long follow_input::read_some(char *buf, std::size_t n)
{
  using clock = std::chrono::steady_clock;
  const clock::time_point since = clock::now();
  bool told = false;
  auto idle_left_s = [&]() -> double {
    return opt_.idle_s - std::chrono::duration<double>(clock::now() - since).count();
  };
  // nothing new: make what was read visible (once per call), then wait
  auto caught_up = [&] {
    if (told) return;
    told = true;
    ++waits_;
    if (on_wait) on_wait();
  };
  for (;;) {
    if (g_stop) return 0;
    if (!regular_) {
      // a pipe or terminal: wait in poll() so that the caller hears of the
      // wait first and an idle limit applies
      struct pollfd pf = {fd_, POLLIN, 0};
      int r = poll(&pf, 1, 0);
      if (r == 0) {
        caught_up();
        if (opt_.idle_s > 0.0 && idle_left_s() <= 0.0) {
          idle_end_ = true;
          return 0;
        }
        int ms = opt_.idle_s > 0.0 ? static_cast<int>(idle_left_s() * 1000.0) + 1 : -1;
        r = poll(&pf, 1, ms);
        if (r == 0) continue;  // the idle limit is checked above
      }
      if (r < 0) {
        if (errno == EINTR) continue;  // a signal: g_stop decides
        return -1;
      }
    }
    ssize_t got = read(fd_, buf, n);
    if (got > 0) {
      offset_ += got;
      return static_cast<long>(got);
    }
    if (got < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      return -1;
    }
    if (!regular_) return 0;  // the pipe's writer closed it
    struct stat sb;
    if (fstat(fd_, &sb) == 0 && static_cast<long long>(sb.st_size) < offset_) {
      std::fprintf(stderr, "the followed log shrank from %lld to %lld bytes (truncated or "
                   "replaced): the samples already navigated are no longer its start\n",
                   offset_, static_cast<long long>(sb.st_size));
      errno = EIO;
      return -1;
    }
    caught_up();
    if (opt_.idle_s > 0.0 && idle_left_s() <= 0.0) {
      idle_end_ = true;
      return 0;
    }
    sleep_s(opt_.poll_s);
  }
}

}  // namespace bn
