// progress.h: the progress display of long runs, shared by the subcommands
// (docs/cli.md "Progress").  On stderr, only when stderr is a terminal and
// --quiet was not given: items done, rate, percent of the input read when its
// size is known (a regular file), elapsed time; redrawn at most every 0.25 s
// on one line.  BORENAV_PROGRESS=1 in the environment shows it even when
// stderr is not a terminal (logs of CI jobs), BORENAV_PROGRESS=0 never.
// The line ends with a carriage return, so a message printed during the run
// (a warning, the error that stops it) starts at the left margin over it.
// Cost when hidden: one branch per tick; when shown, the clock is read every
// 1024 ticks.
#ifndef BN_CLI_PROGRESS_H
#define BN_CLI_PROGRESS_H

#include <chrono>
#include <cstdio>
#include <string>

namespace bn {

class progress {
 public:
  // name: the message prefix ("borenav replay"); in: the input being read
  // (its size and read position give the percent; nullptr or a pipe: no
  // percent); unit: what the items are ("samples").
  progress(const char *name, std::FILE *in, const char *unit, bool quiet);
  ~progress();
  progress(const progress &) = delete;
  progress &operator=(const progress &) = delete;

  // Call once per item with the number done so far.
  void tick(long done)
  {
    if (!on_) return;
    if ((++calls_ & 1023u) != 0) return;
    maybe_draw(done);
  }
  // The final line (100 % when the size was known), ended by a newline.
  void finish(long done);
  bool shown() const { return on_; }

  // Whether progress would show for this stderr and environment.
  static bool wanted(bool quiet);

 private:
  void maybe_draw(long done);
  void draw(long done, bool final);

  std::string name_, unit_;
  std::FILE *in_;
  long long size_ = -1;  // bytes, -1 unknown
  bool on_ = false;
  unsigned long calls_ = 0;
  std::chrono::steady_clock::time_point t0_, last_;
};

}  // namespace bn
#endif
