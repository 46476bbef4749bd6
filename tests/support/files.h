#pragma once
// Test helpers for files: the whole text of a file, writing one. Every test that reads a file
// back uses these (tests include the tests/ folder: #include "support/files.h").

#include <fstream>
#include <sstream>
#include <string>

namespace hgv::test {

// The file's whole content; "" if it cannot be opened (the assertion on the content then fails).
inline std::string ReadText(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

inline void WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

}  // namespace hgv::test
