#include "hgv/report/repo_script.h"

#include <cstdlib>

namespace hgv::report {

std::string ShellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

ScriptRun RunRepoScript(const std::string& script, const std::vector<std::string>& args,
                        const std::string& output) {
  ScriptRun run;
  run.command = "/usr/bin/python3 " + ShellQuote(std::string(HGV_SOURCE_DIR) + "/" + script);
  for (const std::string& a : args) run.command += " " + ShellQuote(a);
  if (!output.empty()) run.command += " >" + ShellQuote(output) + " 2>&1";
  run.status = std::system(run.command.c_str());
  return run;
}

}  // namespace hgv::report
