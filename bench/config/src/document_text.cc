#include "document_text.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "hgv/config/config_error.h"

namespace hgv::config {

namespace {

std::string SizeError(const std::string& source, std::uintmax_t bytes) {
  return source + ": " + std::to_string(bytes) + " bytes, more than the " +
         std::to_string(kMaxDocumentBytes) + " a config document may have";
}

// Length of the UTF-8 sequence at text[i], or 0 where it is not one (RFC 3629, section 4: no
// overlong forms, no surrogates D800-DFFF, nothing above U+10FFFF).
std::size_t SequenceLength(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) -> unsigned {
    return i + k < text.size() ? static_cast<unsigned char>(text[i + k]) : 0x100u;
  };
  const auto in = [&](std::size_t k, unsigned lo, unsigned hi) {
    return byte(k) >= lo && byte(k) <= hi;
  };
  const unsigned b0 = byte(0);
  if (b0 <= 0x7F) return 1;
  if (b0 >= 0xC2 && b0 <= 0xDF) return in(1, 0x80, 0xBF) ? 2 : 0;
  if (b0 >= 0xE0 && b0 <= 0xEF) {
    const unsigned lo = b0 == 0xE0 ? 0xA0 : 0x80;
    const unsigned hi = b0 == 0xED ? 0x9F : 0xBF;
    return in(1, lo, hi) && in(2, 0x80, 0xBF) ? 3 : 0;
  }
  if (b0 >= 0xF0 && b0 <= 0xF4) {
    const unsigned lo = b0 == 0xF0 ? 0x90 : 0x80;
    const unsigned hi = b0 == 0xF4 ? 0x8F : 0xBF;
    return in(1, lo, hi) && in(2, 0x80, 0xBF) && in(3, 0x80, 0xBF) ? 4 : 0;
  }
  return 0;
}

}  // namespace

void CheckDocumentText(const std::string& text, const std::string& source) {
  if (text.size() > kMaxDocumentBytes) throw ConfigError(SizeError(source, text.size()));
  std::size_t line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = SequenceLength(text, i);
    if (n == 0) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(text[i]));
      throw ConfigError(source + ":" + std::to_string(line) + ":" +
                        std::to_string(i - line_start + 1) + ": byte " + hex +
                        " is not valid UTF-8 (a config is UTF-8 text)");
    }
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
    i += n;
  }
}

std::string ReadDocument(const std::string& file) {
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
  if (!ec && bytes > kMaxDocumentBytes) throw ConfigError(SizeError(file, bytes));
  std::ifstream in(file, std::ios::binary);
  if (ec || !in) throw ConfigError(file + ": cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  CheckDocumentText(text.str(), file);
  return text.str();
}

}  // namespace hgv::config
