// hil_cli sim end to end, as a script sees it: the exit code tells a complete run (0), a wrong
// config (2) and a run that left the envelope (3, with the "DIVERGED ... at t" line) apart.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>
#include <utility>

#include "support/files.h"

namespace hgv::test {
namespace hil_cli_test {

namespace fs = std::filesystem;

struct CliRun {
  int exit_code = -1;
  std::string output;
};

CliRun Sim(const std::string& config, const std::string& out) {
  const std::string log = out + ".log";
  const std::string command = std::string(HGV_CLI) + " sim '" + config + "' --out '" + out +
                              "' --no-plots --monte-carlo 0 >'" + log + "' 2>&1";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ReadText(log)};
}

std::string Dir(const std::string& name) {
  const std::string dir = (fs::temp_directory_path() / ("hgv_cli_" + name)).string();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// hil_cli sim on config/paper.yaml with each (line pattern, replacement) applied, in its own folder
// `name`.
CliRun SimEdited(const std::string& name,
                 std::initializer_list<std::pair<std::string, std::string>> edits) {
  const std::string dir = Dir(name);
  std::string text = ReadText(std::string(HGV_SOURCE_DIR) + "/config/paper.yaml");
  for (const auto& [pattern, replacement] : edits) {
    text = std::regex_replace(text, std::regex("\n  " + pattern), "\n  " + replacement);
  }
  WriteText(dir + "/s.yaml", text);
  return Sim(dir + "/s.yaml", dir + "/out");
}

TEST(HilCliSim, ACompleteRunExitsZero) {
  const CliRun r = SimEdited("complete", {{"duration_s: [^\n]*", "duration_s: 0.5"}});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("DIVERGED"), std::string::npos) << r.output;
}

TEST(HilCliSim, ADivergedRunSaysWhenAndExitsThree) {
  const CliRun r = SimEdited("diverged", {{"alpha_deg: 2.0", "alpha_deg: 89.5"},
                                          {"q_degps: 0.0", "q_degps: 900.0"}});
  EXPECT_EQ(r.exit_code, 3) << r.output;
  for (const char* kind : {"proposed", "baseline"}) {
    EXPECT_NE(r.output.find(std::string("DIVERGED: ") + kind +
                            " left the envelope at t = 0.001 s (|alpha| > 90 deg)"),
              std::string::npos)
        << r.output;
  }
  // No flattering 0.0000 sigma for a run that did not fly: each sigma line says so instead.
  for (const char* line : {"sigma_1 (mu   )     diverged    diverged", "sigma_2 (alpha)     diverged    diverged",
                           "sigma_3 (beta )     diverged    diverged"}) {
    EXPECT_NE(r.output.find(line), std::string::npos) << r.output;
  }
  EXPECT_TRUE(fs::exists(fs::temp_directory_path() / "hgv_cli_diverged/out/summary.json"));
}

TEST(HilCliSim, AWrongConfigExitsTwoNamingTheKey) {
  const CliRun r = SimEdited("wrong", {{"V_mps: [^\n]*", "V_mps: -5"}});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("initial_state.V_mps"), std::string::npos) << r.output;
}

}  // namespace hil_cli_test
}  // namespace hgv::test
