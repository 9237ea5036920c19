// commands.h: the subcommands of the `borenav` tool.  Each takes the
// arguments after its name (argv[0] is the subcommand's name) and returns the
// process exit code (docs/cli.md lists them: 0 success, 1 bad input data,
// 2 bad usage or option value, 3 I/O error, 4 navigation failure).
#ifndef BN_CLI_COMMANDS_H
#define BN_CLI_COMMANDS_H

namespace bn {

enum exit_code { EXIT_OK = 0, EXIT_DATA = 1, EXIT_USAGE = 2, EXIT_IO = 3, EXIT_NAV = 4 };

// one declaration per subcommand (main.cpp's table lists them)
int cmd_replay(int argc, char **argv);  // replay.cpp: LN-200 log -> trajectory CSV
int cmd_survey(int argc, char **argv);  // cli/survey.cpp
int cmd_plot(int argc, char **argv);    // plot.cpp: tables -> SVG plots
int cmd_calibrate(int argc, char **argv);  // calibrate.cpp: static multi-position log -> calibration file
int cmd_simulate(int argc, char **argv);  // simulate.cpp
int cmd_allan(int argc, char **argv);   // cli/allan.cpp

}  // namespace bn
#endif
