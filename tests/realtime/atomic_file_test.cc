// Result files are replaced whole: a committed write replaces the old content, an abandoned one
// (an exception before Commit) leaves the old file exactly as it was and no temporary behind, and
// a target that cannot be written is named in the error.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "hgv/realtime/atomic_file.h"
#include "support/files.h"

namespace hgv::realtime {
namespace atomic_file_test {

namespace fs = std::filesystem;

std::string FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("hgv_atomic_file_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

int FilesIn(const std::string& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicFile, CommitReplacesTheWholeFile) {
  const std::string dir = FreshDir("commit");
  const std::string path = dir + "/summary.json";
  test::WriteText(path, "old content that is longer than the new one\n");
  WriteFileAtomically(path, "new\n");
  EXPECT_EQ(test::ReadText(path), "new\n");
  EXPECT_EQ(FilesIn(dir), 1) << "a temporary file was left beside the target";
}

TEST(AtomicFile, AnAbandonedWriteLeavesTheOldFileAndNoTemporary) {
  const std::string dir = FreshDir("abandoned");
  const std::string path = dir + "/history.csv";
  test::WriteText(path, "t_s\n0\n1\n");
  try {
    AtomicFile f(path);
    std::fputs("t_s\n0\n", f.file());  // half of a new file ...
    throw std::runtime_error("the writer failed mid-way");  // ... and no Commit
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(test::ReadText(path), "t_s\n0\n1\n");
  EXPECT_EQ(FilesIn(dir), 1);
}

TEST(AtomicFile, AnUnwritableTargetIsNamed) {
  const std::string path = FreshDir("unwritable") + "/no/such/folder/summary.json";
  try {
    WriteFileAtomically(path, "x");
    FAIL() << "writing into a missing folder succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace atomic_file_test
}  // namespace hgv::realtime
