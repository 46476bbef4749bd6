#pragma once
// `hil sim [CONFIG] [--out DIR] [--monte-carlo N --seed S]`: the model-in-the-loop comparison.

#include <functional>

#include <CLI/CLI.hpp>

namespace hgv::bench::cli {

// Registers the subcommand; when it is selected, `action` is set to what runs it.
void AddSimCommand(CLI::App& app, std::function<int()>& action);

}  // namespace hgv::bench::cli
