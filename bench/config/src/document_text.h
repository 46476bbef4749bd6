#pragma once
// What a config document must be before the YAML parser sees it: small, because a config is a few
// kilobytes and the parser holds a whole document in memory many times over (a 100 MiB file took
// 3.2 GB and over a minute), and valid UTF-8 (RFC 3629), because every text field of it ends in
// the run record (summary.json), whose JSON writer fails on the first invalid byte, after the run.

#include <cstddef>
#include <string>

namespace hgv::config {

constexpr std::size_t kMaxDocumentBytes = std::size_t{1} << 20;  // 1 MiB

// The text of `file`. ConfigError if it cannot be read, is larger than kMaxDocumentBytes (checked
// before it is read), or is not UTF-8.
std::string ReadDocument(const std::string& file);

// ConfigError "<source>: N bytes, more than ..." or "<source>:LINE:COLUMN: byte 0xXX is not valid
// UTF-8 ..." (line and column count from 1; the column in bytes).
void CheckDocumentText(const std::string& text, const std::string& source);

}  // namespace hgv::config
