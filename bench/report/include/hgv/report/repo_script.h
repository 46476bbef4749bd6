#pragma once
// Running one of the repository's Python scripts (the figures: bench/report/scripts/*.py) with
// the system interpreter, /usr/bin/python3 (the guide: Debian's python3-matplotlib, not a venv).
// Every program that draws figures goes through here.

#include <string>
#include <vector>

namespace hgv::report {

struct ScriptRun {
  std::string command;  // the shell command as run, for messages
  int status = -1;      // std::system's status: 0 when the script succeeded
  bool ok() const { return status == 0; }
};

// Runs /usr/bin/python3 <repository>/<script> <args...>. `output`: a file for its stdout and
// stderr ("/dev/null" to drop them), or "" to leave them on this process's.
ScriptRun RunRepoScript(const std::string& script, const std::vector<std::string>& args,
                        const std::string& output = "");

// `s` in single quotes for /bin/sh (a quote inside becomes '\'').
std::string ShellQuote(const std::string& s);

}  // namespace hgv::report
