// option_check.cpp: see option_check.h.
#include "option_check.h"

#include <cstdio>

#include "commands.h"
#include "table_io.h"

namespace bn {

bool number_in(const std::string &opt, const std::string &text, double lo, bool lo_open,
               double hi, bool hi_open, const char *unit, double &v, std::string &err)
{
  if (!parse_double(text.data(), text.data() + text.size(), v)) {
    err = opt + ": '" + text + "' is not a finite number";
    return false;
  }
  bool ok = (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  if (!ok) {
    char range[128];
    std::snprintf(range, sizeof range, "%s%g, %g%s%s%s", lo_open ? "(" : "[", lo, hi,
                  hi_open ? ")" : "]", *unit ? " " : "", unit);
    err = opt + ": " + text + " is out of the valid range " + range;
    return false;
  }
  return true;
}

inline_args::inline_args(int argc, char **argv, std::initializer_list<const char *> flags)
{
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i];
    std::size_t eq = a.find('=');
    if (i > 0 && a.size() > 2 && a[0] == '-' && a[1] == '-' && eq != std::string::npos) {
      std::string name = a.substr(0, eq);
      for (const char *f : flags)
        if (name == f && err_.empty()) err_ = name + ": takes no value";
      args_.push_back(name);
      args_.push_back(a.substr(eq + 1));
    } else {
      args_.push_back(a);
    }
  }
  for (std::string &s : args_) ptr_.push_back(&s[0]);
  ptr_.push_back(nullptr);
}

int inline_args::refuse(const char *cmd) const
{
  std::fprintf(stderr, "borenav %s: %s\n", cmd, err_.c_str());
  return EXIT_USAGE;
}

bool on_bad_line_value(const std::string &v, bool &skip, std::string &err)
{
  skip = v == "skip";
  if (v == "error" || skip) return true;
  err = "--on-bad-line: '" + v + "' is not error or skip";
  return false;
}

int data_or_io(const std::string &err)
{
  return err.find("cannot open") != std::string::npos ? EXIT_IO : EXIT_DATA;
}

}  // namespace bn
