#pragma once
// `hil sim [CONFIG] [--out DIR] [--monte-carlo N --seed S]`: the model-in-the-loop comparison.

#include <functional>

#include "hgv/cmdline/app.h"

namespace hgv::bench::cli {

// Registers the subcommand; when it is selected, `action` is set to what runs it.
void AddSimCommand(cmdline::App& app, std::function<int()>& action);

}  // namespace hgv::bench::cli
