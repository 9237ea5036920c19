// borenav: the command-line tool.  `borenav COMMAND [options]`; main only
// dispatches to the subcommands of commands.h.
#include <cstdio>
#include <cstring>
#if defined(__SSE__) || defined(_M_X64)
#include <xmmintrin.h>
#endif

#include "borenav/bn_config.h"

#include "commands.h"
#include "help.h"

namespace {

int cmd_help(int, char **);

struct command {
  const char *name;
  int (*run)(int, char **);
  const char *summary;
};

const command commands[] = {
  /* one line per subcommand, kept in this order */
  {"help", cmd_help, "borenav help TOPIC: a command's options, or a topic below"},
  {"replay", bn::cmd_replay, "free-inertial navigation of an LN-200 text log to a trajectory CSV"},
  {"plot", bn::cmd_plot, "SVG plots: plan, section, angles, errors vs truth, Allan deviation"},
  {"survey", bn::cmd_survey, "minimum-curvature survey listing of a well plan (--plan PLAN.csv)"},
  {"calibrate", bn::cmd_calibrate, "accelerometer and gyro calibration from a static multi-position log"},
  {"simulate", bn::cmd_simulate, "simulate an error-free IMU log, its truth and depth log"},
  {"allan", bn::cmd_allan, "Allan deviation of a static log: ARW/VRW, bias instability, RRW, SVG plot"},
};

void usage(FILE *f)
{
  std::fprintf(f,
               "usage: borenav COMMAND [options]   (borenav COMMAND --help for its options)\n"
               "commands:\n");
  for (const command &c : commands) std::fprintf(f, "  %-10s %s\n", c.name, c.summary);
  std::fprintf(f, "  --version  print the version\n"
                  "topics (borenav help TOPIC; also man borenav, docs/cli.md):\n");
  bn::help_topics(f);
}

// `borenav help [TOPIC]`: a command's --help, a topic of help.h, or the list
int cmd_help(int argc, char **argv)
{
  if (argc < 2 || !std::strcmp(argv[1], "help")) {
    usage(stdout);
    return 0;
  }
  for (const command &c : commands)
    if (!std::strcmp(argv[1], c.name)) {
      char help_opt[] = "--help";
      char *args[] = {argv[1], help_opt, nullptr};
      return c.run(2, args);
    }
  if (bn::help_topic(argv[1], stdout)) return 0;
  std::fprintf(stderr, "borenav help: no command or topic '%s'\n", argv[1]);
  usage(stderr);
  return bn::EXIT_USAGE;
}

}  // namespace

int main(int argc, char **argv)
{
#if BN_REAL_IS_FLOAT && (defined(__SSE__) || defined(_M_X64))
  // Float build on x86: flush subnormals to zero (MXCSR FTZ | DAZ).  The
  // filter's Joseph update forms products of tiny gains that fall below
  // FLT_MIN; x86 handles those in microcode, 8x slower (bench_ekf: a scalar
  // update 2.7 us -> 0.29 us).  A Cortex-M4F handles subnormals in hardware
  // at full speed, so the firmware needs no such switch; the values flushed
  // are below 1.2e-38 and change no printed digit.
  _mm_setcsr(_mm_getcsr() | 0x8040);
#endif
  if (argc < 2) {
    usage(stderr);
    return bn::EXIT_USAGE;
  }
  if (!std::strcmp(argv[1], "--version")) {
    std::printf("borenav %s\n", BORENAV_VERSION);
    return 0;
  }
  if (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    usage(stdout);
    return 0;
  }
  for (const command &c : commands)
    if (!std::strcmp(argv[1], c.name)) return c.run(argc - 1, argv + 1);
  std::fprintf(stderr, "borenav: unknown command '%s'\n", argv[1]);
  usage(stderr);
  return bn::EXIT_USAGE;
}
