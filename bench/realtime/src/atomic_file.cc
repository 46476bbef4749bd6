#include "hgv/realtime/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace hgv::realtime {

// The pid keeps two writers of one folder (two participants, a test and a run) apart.
AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), tmp_(path_ + ".tmp." + std::to_string(::getpid())) {
  file_ = std::fopen(tmp_.c_str(), "we");
  if (file_ == nullptr) Fail("cannot open a temporary file beside it");
}

AtomicFile::~AtomicFile() {
  if (file_ == nullptr) return;
  std::fclose(file_);
  ::unlink(tmp_.c_str());
}

void AtomicFile::Fail(const char* what) {
  const std::string reason = std::strerror(errno);
  if (file_ != nullptr) {
    std::fclose(file_);
    file_ = nullptr;
  }
  ::unlink(tmp_.c_str());
  throw std::runtime_error("cannot write '" + path_ + "': " + what + ": " + reason);
}

void AtomicFile::Commit() {
  // Data on disk before the name points at it: after a crash the file is old or new, not empty.
  if (std::ferror(file_) || std::fflush(file_) != 0 || ::fsync(::fileno(file_)) != 0) {
    Fail("write failed");
  }
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0) Fail("close failed");
  if (::rename(tmp_.c_str(), path_.c_str()) != 0) Fail("rename over it failed");
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  AtomicFile out(path);
  // A short write sets the stream's error flag, which Commit reports with the path.
  std::fwrite(text.data(), 1, text.size(), out.file());
  out.Commit();
}

}  // namespace hgv::realtime
