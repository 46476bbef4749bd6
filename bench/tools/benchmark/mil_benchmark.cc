// Google Benchmark of the model-in-the-loop pieces: the controller step (observers + law), the plant
// RK4 step, the whole scenario as simulated seconds per second (counter "sim_s_per_wall_s", per CPU
// second; "real_time_factor" per wall second), and a 1000-run Monte Carlo's wall time on 2 threads.
#include <sys/resource.h>

#include <benchmark/benchmark.h>

#include "hgv/actuator/servo_model.h"
#include "hgv/mil/closed_loop.h"
#include "hgv/mil/monte_carlo.h"
#include "hgv/config/scenario_config.h"
#include "hgv/controller/ftc_controller.h"
#include "hgv/plant/hgv_model.h"
#include "hgv/plant/rk4.h"
#include "hgv/plant/ziggurat_normal.h"

namespace {

using hgv::bench::ScenarioConfig;

double ProcessCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

const ScenarioConfig& PaperConfig() {
  static const ScenarioConfig config =
      hgv::bench::LoadScenarioConfig(std::string(HGV_SOURCE_DIR) + "/config/paper.yaml");
  return config;
}

void BM_ControllerStep(benchmark::State& state) {
  const ScenarioConfig& c = PaperConfig();
  hgv::control::ControllerGains gains = c.gains;
  gains.use_observer = state.range(0) != 0;
  hgv::control::FtcController controller(gains, c.vehicle, c.aero_validity);
  const hgv::plant::HgvModel model(c.vehicle, c.uncertainty, c.aero_validity);
  const hgv::plant::StateVector x = c.initial_state.x;
  hgv::control::ControllerInput input{x.segment<3>(hgv::plant::kMu), x.segment<3>(hgv::plant::kP),
                                      model.ComputeAirData(x), {}};
  double t = 0.0;
  for (auto _ : state) {
    // A varying input keeps the observers' nonlinear branches honest.
    input.attitude_rad[1] = x[hgv::plant::kAlpha] + 1e-4 * std::sin(t);
    t += 1e-3;
    benchmark::DoNotOptimize(controller.Step(input, 1e-3));
  }
}
BENCHMARK(BM_ControllerStep)->Arg(1)->Arg(0)->ArgName("with_observer");

void BM_PlantRk4Step(benchmark::State& state) {
  const ScenarioConfig& c = PaperConfig();
  const hgv::plant::HgvModel model(c.vehicle, c.uncertainty, c.aero_validity);
  hgv::plant::StateVector x = c.initial_state.x;
  const Eigen::Vector3d deflection(0.0, -0.06, 0.0);
  const auto f = [&](double, const hgv::plant::StateVector& s) {
    return model.Derivatives(s, deflection);
  };
  const hgv::plant::StateVector x0 = x;
  long k = 0;
  for (auto _ : state) {
    x = hgv::plant::Rk4Step(f, 0.0, x, 1e-3);
    if (++k % 1000 == 0) x = x0;  // stay inside the envelope
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_PlantRk4Step);

void BM_ActuatorStep(benchmark::State& state) {
  const ScenarioConfig& c = PaperConfig();
  hgv::actuator::ActuatorSet actuators(c.servo, c.faults);
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(actuators.Step({0.01, -0.05, 0.02}, t, 1e-3));
    t = t > 20.0 ? 0.0 : t + 1e-3;
  }
}
BENCHMARK(BM_ActuatorStep);

// The measurement noise's unit normal deviate: the standard library's (libstdc++: polar method)
// against the ziggurat the plant uses, on the same engine, in the same run.
void BM_UnitNormal(benchmark::State& state) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> library(0.0, 1.0);
  const hgv::plant::ZigguratNormal ziggurat;
  const bool use_ziggurat = state.range(0) != 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(use_ziggurat ? ziggurat(rng) : library(rng));
  }
}
BENCHMARK(BM_UnitNormal)->Arg(0)->Arg(1)->ArgName("ziggurat");

void BM_WholeScenario(benchmark::State& state) {
  const ScenarioConfig& c = PaperConfig();
  const auto kind = state.range(0) != 0 ? hgv::bench::ControllerKind::kProposed
                                        : hgv::bench::ControllerKind::kBaseline;
  hgv::bench::RunOptions options = hgv::bench::DefaultRunOptions(c, kind);
  options.record_history = false;
  double simulated_s = 0.0;
  for (auto _ : state) {
    const hgv::bench::RunResult r = hgv::bench::RunClosedLoop(c, options);
    simulated_s += r.simulated_s;
    benchmark::DoNotOptimize(r.sigma_deg);
  }
  // Simulated seconds per wall second: the real-time factor.
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WholeScenario)->Arg(1)->Arg(0)->ArgName("proposed")->Unit(benchmark::kMillisecond);
// The same per wall second: simulated seconds per elapsed second, the real-time factor proper.
BENCHMARK(BM_WholeScenario)
    ->Arg(1)
    ->Arg(0)
    ->ArgName("proposed")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Name("BM_WholeScenarioWall");

// 1000 paired runs (2000 closed loops) of the paper's scenario on 2 worker threads, as
// `./bench/hil sim --monte-carlo 1000 --threads 2` runs them (issue 13: at most 30 s on 2 cores).
void BM_MonteCarlo1000(benchmark::State& state) {
  const ScenarioConfig& c = PaperConfig();
  const int runs = static_cast<int>(state.range(0));
  const double cpu0_s = ProcessCpuSeconds();
  for (auto _ : state) {
    const hgv::bench::MonteCarloSummary mc = hgv::bench::RunMonteCarlo(c, runs, 1, 2);
    benchmark::DoNotOptimize(mc.win_fraction);
  }
  // On a shared machine the wall time says how busy it was; the CPU time of all threads over the
  // two workers is what two cores of one's own would take.
  const double cpu_s = ProcessCpuSeconds() - cpu0_s;
  state.counters["paired_runs"] = runs;
  state.counters["cpu_s_all_threads"] = cpu_s;
  state.counters["s_on_2_free_cores"] = cpu_s / 2.0;
}
BENCHMARK(BM_MonteCarlo1000)
    ->Arg(1000)
    ->ArgName("runs")
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
