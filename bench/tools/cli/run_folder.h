#pragma once
// Where a run's outputs go: runs/<scenario>-<local time>/ unless --out names a folder.

#include <string>

namespace hgv::bench::cli {

std::string MakeRunFolder(const std::string& requested, const std::string& scenario);
void CopyFile(const std::string& from, const std::string& to);
// Runs bench/plot/<script> on the folder; returns false (with a message on stderr) if it failed.
bool RunPlotScript(const std::string& script, const std::string& folder);

}  // namespace hgv::bench::cli
