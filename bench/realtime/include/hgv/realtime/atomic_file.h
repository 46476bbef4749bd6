#pragma once
// Result files (summary.json, latency.json, histories, the plan) are written whole or not at all:
// the text goes to a temporary file beside the target, is flushed to disk, and is renamed over
// the target. rename(2) within one folder is atomic, so a reader (or a run killed mid-write)
// sees either the previous complete file or the new complete one, never a truncated one.

#include <cstdio>
#include <string>

namespace hgv::realtime {

// A file being written: fprintf into file(), then Commit(). Destroyed without Commit (an
// exception on the way), it removes its temporary file and leaves the target as it was.
// Errors throw std::runtime_error naming the target path and errno's text.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* file() const { return file_; }
  void Commit();

 private:
  [[noreturn]] void Fail(const char* what);

  std::string path_;
  std::string tmp_;
  std::FILE* file_ = nullptr;
};

void WriteFileAtomically(const std::string& path, const std::string& text);

}  // namespace hgv::realtime
