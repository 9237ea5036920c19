// input_check.h: the byte-level checks every borenav file reader shares
// (docs/formats.md, "What the readers accept and refuse"): the longest line
// accepted, and control characters (binary data) in a line.
#ifndef BN_CLI_INPUT_CHECK_H
#define BN_CLI_INPUT_CHECK_H

#include <cstddef>
#include <string>

namespace bn {

// The largest |t_s| of any time in a log or table (s): 1e10 s (317 years)
// admits Unix-epoch time stamps; more is a corrupt value.
constexpr double kMaxAbsTime_s = 1e10;

// The longest line any reader accepts (bytes, without its '\n'; a CR of a
// CRLF line end counts).  A longer line is refused, never cut.
constexpr std::size_t kMaxLineBytes = 65535;

// The first control byte of the line [b, e) (a byte below 0x20 other than
// TAB, or DEL 0x7f; a CR as the line's last byte is a CRLF end and allowed),
// or nullptr when there is none.
const char *find_control(const char *b, const char *e);

// "control character 0xNN at byte K (binary data?)" for the byte at `at` of
// the line starting at b.
std::string control_reason(const char *b, const char *at);

// Every line of a configuration text (`key = value` files read whole):
// no line longer than kMaxLineBytes, no control characters.  False with
// err = "name:line: reason" on the first bad line.
bool check_config_text(const std::string &text, const std::string &name, std::string &err);

// A configuration file is read whole; it may not exceed this size (bytes):
// a scenario or specification is a few kilobytes, so a larger file is not
// one (a log given by mistake).
constexpr std::size_t kMaxConfigBytes = 1 << 20;

// Reads a configuration file whole into text.  False with err =
// "path:0: reason" when it cannot be opened or read, or exceeds
// kMaxConfigBytes.
bool read_config_file(const std::string &path, std::string &text, std::string &err);

}  // namespace bn
#endif
