#pragma once
// The exit codes of the bench's programs (hil_cli sim, hil_launcher), so that a script or CI job
// tells a diverged run from a broken bench without reading the output.

namespace hgv::report {

enum ExitCode : int {
  kExitComplete = 0,     // every run ran every step
  kExitRunFailed = 1,    // a participant died, stalled, failed; or the bench could not start
  kExitConfigError = 2,  // the config is wrong: nothing was started
  kExitDiverged = 3,     // a run left the model's envelope ("DIVERGED: ... at t = ...")
  kExitInterrupted = 130,
};

}  // namespace hgv::report
