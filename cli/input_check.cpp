// input_check.cpp: see input_check.h.
#include "input_check.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace bn {

const char *find_control(const char *b, const char *e)
{
  for (const char *p = b; p < e; ++p) {
    const unsigned char c = static_cast<unsigned char>(*p);
    if (c == '\t') continue;
    if (c == '\r' && p + 1 == e) continue;  // CRLF line end
    if (c < 0x20 || c == 0x7f) return p;
  }
  return nullptr;
}

std::string control_reason(const char *b, const char *at)
{
  char m[96];
  std::snprintf(m, sizeof m, "control character 0x%02x at byte %ld (binary data?)",
                static_cast<unsigned>(static_cast<unsigned char>(*at)),
                static_cast<long>(at - b) + 1);
  return m;
}

bool check_config_text(const std::string &text, const std::string &name, std::string &err)
{
  const char *p = text.data(), *end = p + text.size();
  long ln = 0;
  while (p < end) {
    const char *nl = static_cast<const char *>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
    const char *e = nl ? nl : end;
    ++ln;
    const std::string where = name + ":" + std::to_string(ln) + ": ";
    if (static_cast<std::size_t>(e - p) > kMaxLineBytes) {
      err = where + "line longer than " + std::to_string(kMaxLineBytes) + " bytes";
      return false;
    }
    if (const char *c = find_control(p, e)) {
      err = where + control_reason(p, c);
      return false;
    }
    p = nl ? nl + 1 : end;
  }
  return true;
}

bool read_config_file(const std::string &path, std::string &text, std::string &err)
{
  std::FILE *f = std::fopen(path.c_str(), "rb");
  if (!f) {
    err = path + ":0: cannot open: " + std::strerror(errno);
    return false;
  }
  text.clear();
  char buf[4096];
  std::size_t n;
  bool big = false;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) {
    text.append(buf, n);
    if (text.size() > kMaxConfigBytes) {
      big = true;
      break;
    }
  }
  const bool bad = std::ferror(f) != 0;
  std::fclose(f);
  if (big) {
    err = path + ":0: larger than " + std::to_string(kMaxConfigBytes) +
          " bytes: not a configuration file";
    return false;
  }
  if (bad) {
    err = path + ":0: read error";
    return false;
  }
  return true;
}

}  // namespace bn
