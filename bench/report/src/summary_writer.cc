#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "hgv/actuator/fault_profile.h"
#include "hgv/realtime/latency_report.h"
#include "hgv/report/report.h"

namespace hgv::bench {

namespace {

const char* const kChannels[3] = {"mu", "alpha", "beta"};

// JSON has no NaN/inf: those become null.
nlohmann::json Num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json Array3(const std::array<double, 3>& a) {
  return nlohmann::json::array({Num(a[0]), Num(a[1]), Num(a[2])});
}

nlohmann::json DistributionJson(const std::array<Distribution, 3>& d) {
  nlohmann::json j;
  j["mean"] = Array3({d[0].mean, d[1].mean, d[2].mean});
  j["median"] = Array3({d[0].median, d[1].median, d[2].median});
  j["p95"] = Array3({d[0].p95, d[1].p95, d[2].p95});
  j["worst"] = Array3({d[0].worst, d[1].worst, d[2].worst});
  return j;
}

const RunResult* Find(const std::vector<RunResult>& results, ControllerKind kind) {
  for (const auto& r : results) {
    if (r.controller == kind) return &r;
  }
  return nullptr;
}

// Observer errors per channel and command effort per surface, baseline then proposed.
void PrintEffortTable(std::ostream& out, const RunResult* b, const RunResult* p) {
  char line[200];
  out << "observer RMS error        baseline (z = 0)      proposed       [mu, alpha, beta]\n";
  for (int i = 0; i < 3; ++i) {
    std::snprintf(line, sizeof line, "  z2 - Delta_1 %-5s    %10.3e rad/s    %10.3e rad/s\n",
                  kChannels[i], b ? b->observer.z2_rms_error_radps[i] : NAN,
                  p ? p->observer.z2_rms_error_radps[i] : NAN);
    out << line;
  }
  for (int i = 0; i < 3; ++i) {
    std::snprintf(line, sizeof line, "  z4 - Delta_3 %-5s    %10.3e rad/s2   %10.3e rad/s2\n",
                  kChannels[i], b ? b->observer.z4_rms_error_radps2[i] : NAN,
                  p ? p->observer.z4_rms_error_radps2[i] : NAN);
    out << line;
  }
  out << "command effort (chatter: RMS of the command's change per control period, deg; TV: total "
         "variation, deg/s)\n"
         "  surface      baseline: chatter        TV  rate-lim  |  proposed: chatter        TV  "
         "rate-lim\n";
  for (int i = 0; i < 3; ++i) {
    const auto cell = [i](const RunResult* r, int what) -> double {
      if (!r) return NAN;
      return what == 0 ? r->effort.chatter_rms_deg[i]
                       : what == 1 ? r->effort.total_variation_degps[i]
                                   : 100.0 * r->effort.rate_limited_fraction[i];
    };
    std::snprintf(line, sizeof line,
                  "  %-9s  %19.4f  %8.1f  %6.2f %%  |  %17.4f  %8.1f  %6.2f %%\n",
                  actuator::SurfaceName(i), cell(b, 0), cell(b, 1), cell(b, 2), cell(p, 0),
                  cell(p, 1), cell(p, 2));
    out << line;
  }
}

}  // namespace

nlohmann::json ControllerJson(const RunResult& r) {
  nlohmann::json j;
  j["sigma_deg"] = Array3(r.sigma_deg);
  nlohmann::json sat;
  for (int i = 0; i < 3; ++i) {
    sat[actuator::SurfaceName(i)] = {{"position_limited_s", r.saturation[i].position_limited_s},
                         {"rate_limited_s", r.saturation[i].rate_limited_s},
                         {"first_saturation_s", Num(r.saturation[i].first_saturation_s < 0
                                                        ? NAN
                                                        : r.saturation[i].first_saturation_s)}};
  }
  j["saturation_s"] = sat;
  // Observer quality (channels mu, alpha, beta) and command effort (surfaces aileron, elevator,
  // rudder): NOTES.md item 15's comparison of estimate and truth.
  j["observer"] = {{"z2_rms_error_radps", Array3(r.observer.z2_rms_error_radps)},
                   {"z4_rms_error_radps2", Array3(r.observer.z4_rms_error_radps2)},
                   {"samples", r.observer.samples}};
  j["command_effort"] = {{"surfaces", {"aileron", "elevator", "rudder"}},
                         {"chatter_rms_deg", Array3(r.effort.chatter_rms_deg)},
                         {"total_variation_degps", Array3(r.effort.total_variation_degps)},
                         {"rate_limited_fraction", Array3(r.effort.rate_limited_fraction)}};
  j["diverged"] = r.diverged;
  j["diverged_at_s"] = Num(r.diverged ? r.diverged_at_s : NAN);
  j["diverged_reason"] = r.diverged ? nlohmann::json(r.diverged_reason) : nlohmann::json();
  j["simulated_s"] = r.simulated_s;
  j["control_steps"] = r.control_steps;
  j["non_finite_replaced"] = r.non_finite_replaced;
  j["aero_clamped_steps"] = r.aero_clamped_steps;
  return j;
}

nlohmann::json MonteCarloJson(const MonteCarloSummary& mc, std::uint64_t seed) {
  nlohmann::json j;
  j["runs"] = mc.runs.size();
  j["seed"] = seed;
  j["channels"] = {"mu", "alpha", "beta"};
  j["proposed"]["sigma_deg"] = DistributionJson(mc.proposed_sigma);
  j["baseline"]["sigma_deg"] = DistributionJson(mc.baseline_sigma);
  j["improvement_pct"]["median"] = Array3(mc.improvement_median_pct);
  const auto& ci = mc.improvement_median_ci_pct;
  j["improvement_pct"]["median_ci95"] = nlohmann::json::array(
      {Array3({ci[0].low, ci[1].low, ci[2].low}), Array3({ci[0].high, ci[1].high, ci[2].high})});
  j["improvement_pct"]["ci"] = {{"level", kConfidenceLevel},
                                {"method", "percentile bootstrap of the median"},
                                {"resamples", kBootstrapResamples},
                                {"layout", "[[low mu, alpha, beta], [high mu, alpha, beta]]"}};
  j["improvement_pct"]["min"] = Array3(mc.improvement_min_pct);
  j["improvement_pct"]["max"] = Array3(mc.improvement_max_pct);
  j["win_fraction"] = Array3(mc.win_fraction);
  j["diverged_runs"] = mc.diverged_runs;
  return j;
}

nlohmann::json SummaryJson(const ScenarioConfig& config, const std::vector<RunResult>& results,
                           const std::string& mode) {
  nlohmann::json j;
  j["scenario"] = config.name;
  j["config"] = config.source_path;
  j["mode"] = mode;
  j["seed"] = config.seed;
  j["duration_s"] = config.duration_s;
  j["plant_step_s"] = config.steps.plant_step_s;
  j["control_period_s"] = config.steps.control_period_s;
  j["channels"] = {"mu", "alpha", "beta"};
  for (const auto& r : results) j["controllers"][ToString(r.controller)] = ControllerJson(r);
  const RunResult* p = Find(results, ControllerKind::kProposed);
  const RunResult* b = Find(results, ControllerKind::kBaseline);
  if (p && b) j["improvement_pct"] = Array3(ImprovementPct(p->sigma_deg, b->sigma_deg));
  j["paper"]["proposed_sigma_deg"] = Array3(PaperFigures::kProposedSigmaDeg);
  j["paper"]["baseline_sigma_deg"] = Array3(PaperFigures::kBaselineSigmaDeg);
  j["paper"]["improvement_pct"] = Array3(PaperFigures::kImprovementPct);
  return j;
}

void WriteJson(const nlohmann::json& j, const std::string& path) {
  realtime::WriteJsonFile(path, j);
}

namespace {

// A diverged run has no sigma worth a number: its cells say so instead of a small, flattering one.
std::string SigmaCell(const RunResult* r, int channel) {
  char cell[16];
  if (r == nullptr) return "      nan";
  if (r->diverged) return " diverged";
  std::snprintf(cell, sizeof cell, "%9.4f", r->sigma_deg[channel]);
  return cell;
}

}  // namespace

void PrintSigmaTable(std::ostream& out, const std::vector<RunResult>& results) {
  const RunResult* p = Find(results, ControllerKind::kProposed);
  const RunResult* b = Find(results, ControllerKind::kBaseline);
  out << "sigma (eq. 44, deg)   baseline    proposed   improvement |  paper: baseline proposed "
         "improvement\n";
  std::array<double, 3> imp{NAN, NAN, NAN};
  if (p && b && !p->diverged && !b->diverged) imp = ImprovementPct(p->sigma_deg, b->sigma_deg);
  char line[200];
  for (int i = 0; i < 3; ++i) {
    std::snprintf(line, sizeof line,
                  "sigma_%d (%-5s)    %s   %s   %9.2f %%  |  %7.2f  %7.2f   %7.2f %%\n", i + 1,
                  kChannels[i], SigmaCell(b, i).c_str(), SigmaCell(p, i).c_str(), imp[i],
                  PaperFigures::kBaselineSigmaDeg[i], PaperFigures::kProposedSigmaDeg[i],
                  PaperFigures::kImprovementPct[i]);
    out << line;
  }
  PrintEffortTable(out, b, p);
  for (const auto& r : results) {
    if (r.diverged) out << DivergenceLine(r) << "\n";
  }
}

std::string DivergenceLine(const RunResult& r) {
  std::ostringstream line;
  line << "DIVERGED: " << ToString(r.controller) << " left the envelope at t = " << r.diverged_at_s
       << " s" << (r.diverged_reason.empty() ? "" : " (" + r.diverged_reason + ")")
       << "; no sigma (summary.json keeps the one up to there)";
  return line.str();
}

void PrintMonteCarloTable(std::ostream& out, const MonteCarloSummary& mc) {
  char line[240];
  out << "Monte Carlo, " << mc.runs.size()
      << " paired runs (the headline; sigma in deg; improvement per run, 95 % bootstrap CI of its "
         "median)\n";
  out << "channel   baseline median/p95    proposed median/p95   median improvement [95 % CI]   "
         "proposed wins\n";
  for (int i = 0; i < 3; ++i) {
    std::snprintf(line, sizeof line,
                  "%-7s   %7.4f / %7.4f     %7.4f / %7.4f     %7.2f %% [%6.2f, %6.2f]       %6.3f\n",
                  kChannels[i], mc.baseline_sigma[i].median, mc.baseline_sigma[i].p95,
                  mc.proposed_sigma[i].median, mc.proposed_sigma[i].p95,
                  mc.improvement_median_pct[i], mc.improvement_median_ci_pct[i].low,
                  mc.improvement_median_ci_pct[i].high, mc.win_fraction[i]);
    out << line;
  }
  std::snprintf(line, sizeof line, "improvement over the runs: min %.1f / %.1f / %.1f %%, max %.1f / %.1f / %.1f %%\n",
                mc.improvement_min_pct[0], mc.improvement_min_pct[1], mc.improvement_min_pct[2],
                mc.improvement_max_pct[0], mc.improvement_max_pct[1], mc.improvement_max_pct[2]);
  out << line;
  if (mc.diverged_runs > 0) out << "WARNING: " << mc.diverged_runs << " runs left the envelope\n";
}

}  // namespace hgv::bench
