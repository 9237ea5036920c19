// follow_input.h: read a log that is still being written (`borenav replay
// --follow`), as at the rig and as the thesis's real-time interface did.
//
// A byte source for ln200_reader (ln200_options::read_some): it returns
// what the file holds beyond what was read so far, at once; when there is
// nothing new it first calls the caller's on_wait hook (replay flushes its
// rows and rewrites its station listing there, so every sample read is in
// the outputs before the reader sleeps), then waits and looks again:
//   - a regular file: polls its end every poll_s seconds (0.05 s default);
//     a file that shrinks (truncated or replaced by a shorter one) is an
//     error, since the samples already navigated are no longer its start;
//   - a pipe, FIFO or terminal (stdin): waits in poll(), which returns as
//     soon as the writer writes; the end is also the writer closing it.
// The input ends (read_some returns 0, as at the end of a file) when no
// byte has arrived for idle_s seconds (0: never), or on SIGINT or SIGTERM
// once install_stop_signals() has been called: replay then finishes as for
// a complete log (its last rows, the station listing, the summary).
//
// Latency: a sample is in the outputs within poll_s of its line's
// completion in the file, plus the time to navigate what came with it
// (measured in docs/cli.md, "--follow").  POSIX (read, fstat, nanosleep,
// sigaction): host code only.
#ifndef BN_CLI_FOLLOW_INPUT_H
#define BN_CLI_FOLLOW_INPUT_H

#include <cstddef>
#include <cstdio>
#include <functional>

namespace bn {

struct follow_options {
  double idle_s = 0.0;   // end after this long without new bytes (s); 0 = never
  double poll_s = 0.05;  // how often a regular file's end is looked at (s)
};

class follow_input {
 public:
  // f: the open log (the caller owns and closes it).
  follow_input(std::FILE *f, const follow_options &opt);

  // Up to n bytes into buf: > 0 bytes read, 0 = the input ended (idle,
  // signal, end of a pipe), -1 = error (errno set; a shrinking file: EIO).
  long read_some(char *buf, std::size_t n);

  std::function<void()> on_wait;  // called before each wait (may be empty)

  bool ended_by_signal() const;
  bool ended_by_idle() const { return idle_end_; }
  long waits() const { return waits_; }  // how many times the input was caught up with

  // SIGINT and SIGTERM end a follow instead of killing the process
  // (installed without SA_RESTART, so a blocked read() returns).
  static void install_stop_signals();

 private:
  int fd_;
  follow_options opt_;
  bool regular_ = false;
  long long offset_ = 0;  // bytes read so far
  bool idle_end_ = false;
  long waits_ = 0;
};

}  // namespace bn
#endif
