// option_check.h: the option-value checks the subcommands share (docs/cli.md,
// "Option values"): one message form for a bad number and its valid range,
// and the `--name=value` form for every subcommand.
#ifndef BN_CLI_OPTION_CHECK_H
#define BN_CLI_OPTION_CHECK_H

#include <initializer_list>
#include <string>
#include <vector>

namespace bn {

// One numeric option value, exactly parsed (std::from_chars) and checked
// against [lo, hi], with open ends where lo_open / hi_open.  False with
//   "OPT: 'TEXT' is not a finite number" or
//   "OPT: TEXT is out of the valid range (LO, HI] UNIT".
bool number_in(const std::string &opt, const std::string &text, double lo, bool lo_open,
               double hi, bool hi_open, const char *unit, double &v, std::string &err);

// The value of --on-bad-line (replay, allan, calibrate): "error" or "skip";
// false with "--on-bad-line: 'V' is not error or skip".
bool on_bad_line_value(const std::string &v, bool &skip, std::string &err);

// The exit code of a file that could not be read: EXIT_IO when it cannot be
// opened, else EXIT_DATA (bad data), as docs/cli.md's table.
int data_or_io(const std::string &err);

// The arguments with every "--name=value" split into "--name" "value", so a
// subcommand's parser sees one form.  flags: the options that take no value;
// "--flag=..." is refused (error() says so).
class inline_args {
 public:
  inline_args(int argc, char **argv, std::initializer_list<const char *> flags);
  bool ok() const { return err_.empty(); }
  const std::string &error() const { return err_; }
  // Prints "borenav CMD: <error>" on stderr and returns EXIT_USAGE.
  int refuse(const char *cmd) const;
  int argc() const { return static_cast<int>(ptr_.size()) - 1; }
  char **argv() { return ptr_.data(); }

 private:
  std::vector<std::string> args_;
  std::vector<char *> ptr_;  // into args_, null-terminated like argv
  std::string err_;
};

}  // namespace bn
#endif
