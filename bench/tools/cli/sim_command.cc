#include "sim_command.h"

#include <chrono>
#include <iostream>
#include <memory>
#include <thread>

#include "hgv/config/scenario_config.h"
#include "hgv/mil/closed_loop.h"
#include "hgv/mil/monte_carlo.h"
#include "hgv/report/exit_code.h"
#include "hgv/report/repo_script.h"
#include "hgv/report/report.h"
#include "hgv/report/run_folder.h"

namespace hgv::bench::cli {

namespace {

struct SimArgs {
  std::string config = "config/paper.yaml";
  std::string out;
  int monte_carlo = -1;  // -1: the scenario's monte_carlo.runs
  std::uint64_t seed = 1;
  int threads = 0;
  bool plots = true;
};

// bench/report/scripts/plot_run.py on the folder; a failure is a warning (the numbers stand).
void DrawFigures(const std::string& dir) {
  const report::ScriptRun plot = report::RunRepoScript("bench/report/scripts/plot_run.py", {dir});
  if (!plot.ok()) {
    std::cerr << "warning: figures not made: '" << plot.command << "' exited with " << plot.status
              << " (is python3-matplotlib installed?)\n";
  }
}

int RunSim(const SimArgs& args) {
  const ScenarioConfig config = LoadScenarioConfig(args.config);
  const std::string dir = report::MakeRunFolder(args.out, config.name);
  report::CopyFile(args.config, dir + "/config.yaml");

  const auto t0 = std::chrono::steady_clock::now();
  std::vector<RunResult> results;
  bool diverged = false;
  for (ControllerKind kind : config.controllers) {
    results.push_back(RunClosedLoop(config, DefaultRunOptions(config, kind)));
    WriteHistoryCsv(results.back(), dir + "/history_" + ToString(kind) + ".csv");
    if (results.back().diverged) {
      diverged = true;
      std::cerr << DivergenceLine(results.back()) << "\n" << std::flush;
    }
  }
  const double single_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  nlohmann::json summary = SummaryJson(config, results, "model-in-the-loop");
  std::cout << "scenario " << config.name << " (" << args.config << "), " << config.duration_s
            << " s, model-in-the-loop\none run, noise seed " << config.seed
            << " (one draw of the noise: judge on the Monte Carlo below)\n";
  PrintSigmaTable(std::cout, results);

  const int mc_runs = args.monte_carlo >= 0 ? args.monte_carlo : config.monte_carlo.runs;
  if (mc_runs > 0) {
    const int threads =
        args.threads > 0 ? args.threads : std::max(1u, std::thread::hardware_concurrency());
    const auto t1 = std::chrono::steady_clock::now();
    const MonteCarloSummary mc = RunMonteCarlo(config, mc_runs, args.seed, threads);
    const double mc_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    summary["monte_carlo"] = MonteCarloJson(mc, args.seed);
    WriteMonteCarloCsv(mc, dir + "/monte_carlo.csv");
    std::cout << "\n";
    PrintMonteCarloTable(std::cout, mc);
    std::cout << "(" << mc_runs << " x 2 runs in " << mc_s << " s on " << threads << " threads)\n";
  }
  summary["wall_time_single_runs_s"] = single_s;
  WriteJson(summary, dir + "/summary.json");
  if (args.plots) DrawFigures(dir);
  std::cout << "results in " << dir << "/ (summary.json, history_*.csv"
            << (mc_runs > 0 ? ", monte_carlo.csv" : "") << (args.plots ? ", *.png" : "") << ")\n";
  return diverged ? report::kExitDiverged : report::kExitComplete;
}

}  // namespace

void AddSimCommand(cmdline::App& app, std::function<int()>& action) {
  auto args = std::make_shared<SimArgs>();
  cmdline::Command sim = app.AddSubcommand(
      "sim", "model-in-the-loop: both controllers on one scenario, sigma table, figures");
  sim.AddOption("config", args->config, "scenario YAML").Check(cmdline::Check::ExistingFile());
  sim.AddOption("--out", args->out, "output folder (default runs/<scenario>-<time>/)");
  sim.AddOption("--monte-carlo", args->monte_carlo,
                "paired Monte Carlo runs (default: the scenario's monte_carlo.runs; 0: none)")
      .Check(cmdline::Check::Range(0, 100000));
  sim.AddOption("--seed", args->seed, "Monte Carlo master seed");
  sim.AddOption("--threads", args->threads, "Monte Carlo worker threads (default: all cores)")
      .Check(cmdline::Check::Range(1, 256));
  sim.AddFlag("!--no-plots", args->plots, "skip the PNG figures");
  sim.Callback([args, &action]() { action = [args]() { return RunSim(*args); }; });
}

}  // namespace hgv::bench::cli
