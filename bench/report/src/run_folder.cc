#include "hgv/report/run_folder.h"

#include <ctime>
#include <filesystem>
#include <stdexcept>

namespace hgv::report {

namespace fs = std::filesystem;

std::string MakeRunFolder(const std::string& requested, const std::string& prefix) {
  std::string dir = requested;
  if (dir.empty()) {
    char stamp[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
    dir = "runs/" + prefix + "-" + stamp;
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create the output folder: " + ec.message());
  return dir;
}

void CopyFile(const std::string& from, const std::string& to) {
  std::error_code ec;
  fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
  if (ec) throw std::runtime_error("cannot copy " + from + " to " + to + ": " + ec.message());
}

}  // namespace hgv::report
