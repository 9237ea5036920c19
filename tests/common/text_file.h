// text_file.h: test helpers for the host readers (C++): a temporary stream
// holding given bytes, and a bitwise comparison of doubles.
#ifndef BN_TEST_TEXT_FILE_H
#define BN_TEST_TEXT_FILE_H

#include <cstdio>
#include <cstring>
#include <string>

// An anonymous temporary file holding text, rewound (the caller fcloses it).
inline std::FILE *file_with(const std::string &text)
{
  std::FILE *f = std::tmpfile();
  std::fwrite(text.data(), 1, text.size(), f);
  std::rewind(f);
  return f;
}

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

#endif
