#pragma once
// Where a run's outputs go: the folder --out names, or runs/<prefix>-<local time>/ (e.g.
// runs/paper-20261215-204200/). Every program that writes a run folder makes it here.

#include <string>

namespace hgv::report {

// Creates `requested`, or runs/<prefix>-<YYYYmmdd-HHMMSS> when it is empty, and returns it.
// Throws std::runtime_error naming the folder that cannot be made.
std::string MakeRunFolder(const std::string& requested, const std::string& prefix);

// Copies `from` to `to` (replacing it); throws std::runtime_error naming both.
void CopyFile(const std::string& from, const std::string& to);

}  // namespace hgv::report
