#include "run_folder.h"

#include <ctime>
#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace hgv::bench::cli {

namespace fs = std::filesystem;

std::string MakeRunFolder(const std::string& requested, const std::string& scenario) {
  std::string dir = requested;
  if (dir.empty()) {
    char stamp[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
    dir = "runs/" + scenario + "-" + stamp;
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

bool RunPlotScript(const std::string& script, const std::string& folder) {
  const std::string path = std::string(HGV_SOURCE_DIR) + "/bench/report/scripts/" + script;
  const std::string command = "/usr/bin/python3 '" + path + "' '" + folder + "'";
  const int status = std::system(command.c_str());
  if (status != 0) {
    std::cerr << "warning: figures not made: '" << command << "' exited with " << status
              << " (is python3-matplotlib installed?)\n";
    return false;
  }
  return true;
}

}  // namespace hgv::bench::cli
