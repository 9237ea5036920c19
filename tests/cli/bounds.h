// bounds.h: the `NAME=VALUE` bounds of the test tools that check a run
// against figures (azimuth_check, station_mc).  parse() takes one argument
// (false with a message for a value that is not a finite number),
// known() refuses names a tool does not have, and check() prints
// "FAIL name: value > bound" (or <) and counts it when a figure given a
// bound is outside it.  Header-only.
#ifndef BN_TESTS_BOUNDS_H
#define BN_TESTS_BOUNDS_H

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace bn_test {

class bounds {
 public:
  explicit bounds(const char *tool) : tool_(tool) {}
  // true when arg has an '=': parsed into the bounds (ok false if its value
  // is not a finite number; the message printed)
  bool parse(const std::string &arg, bool &ok)
  {
    const std::size_t eq = arg.find('=');
    ok = true;
    if (eq == std::string::npos) return false;
    char *end = nullptr;
    const double v = std::strtod(arg.c_str() + eq + 1, &end);
    if (!end || *end != '\0' || !std::isfinite(v)) {
      std::fprintf(stderr, "%s: '%s' is not NAME=NUMBER\n", tool_, arg.c_str());
      ok = false;
    } else {
      v_[arg.substr(0, eq)] = v;
    }
    return true;
  }
  // false (with a message) when a bound's name is not among names
  bool known(const std::vector<std::string> &names) const
  {
    for (const auto &b : v_) {
      bool ok = false;
      for (const std::string &k : names) ok = ok || b.first == k;
      if (!ok) {
        std::fprintf(stderr, "%s: unknown bound '%s'\n", tool_, b.first.c_str());
        return false;
      }
    }
    return true;
  }
  double get(const std::string &name, double fallback) const
  {
    auto it = v_.find(name);
    return it == v_.end() ? fallback : it->second;
  }
  // a maximum (is_max) or a minimum on the figure v
  void check(const std::string &name, double v, bool is_max)
  {
    auto it = v_.find(name);
    if (it == v_.end()) return;
    if (is_max ? v <= it->second : v >= it->second) return;
    std::printf("FAIL %s: %.4g %s %.4g\n", name.c_str(), v, is_max ? ">" : "<", it->second);
    ++failed_;
  }
  int failed() const { return failed_; }

 private:
  const char *tool_;
  std::map<std::string, double> v_;
  int failed_ = 0;
};

}  // namespace bn_test
#endif  // BN_TESTS_BOUNDS_H
