#pragma once
// The paper's tracking index (44) and the comparison statistics reported beside it.

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace hgv::bench {

// sigma_i = sqrt(1/(t2 - t1) * integral |y1_i|^2 dt), eq. (44), by the rectangle rule on equally
// spaced samples.
class SigmaAccumulator {
 public:
  void Add(const Eigen::Vector3d& tracking_error_rad);
  std::array<double, 3> SigmaDeg() const;
  long samples() const { return n_; }

 private:
  Eigen::Vector3d sum_sq_ = Eigen::Vector3d::Zero();
  long n_ = 0;
};

// RMS of an estimate's error per component, e.g. z2 - Delta_1 (no unit conversion).
class RmsErrorAccumulator {
 public:
  void Add(const Eigen::Vector3d& estimate, const Eigen::Vector3d& truth);
  std::array<double, 3> Rms() const;
  long samples() const { return n_; }

 private:
  Eigen::Vector3d sum_sq_ = Eigen::Vector3d::Zero();
  long n_ = 0;
};

// Command chatter per surface, from the command of every control period in order: the RMS of
// u_k - u_{k-1} (deg per control period) and the total variation sum |u_k - u_{k-1}| per second of
// run (deg/s). What wears hydraulic actuators, which a sigma does not show.
class ChatterAccumulator {
 public:
  void Add(const Eigen::Vector3d& command_rad);
  std::array<double, 3> RmsStepDeg() const;
  // Over `duration_s` (the run's simulated time).
  std::array<double, 3> TotalVariationDegps(double duration_s) const;

 private:
  Eigen::Vector3d previous_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_sq_ = Eigen::Vector3d::Zero(), sum_abs_ = Eigen::Vector3d::Zero();
  long differences_ = 0;
  bool started_ = false;
};

// 100 (1 - proposed / baseline) per channel: the paper's "improved rate".
std::array<double, 3> ImprovementPct(const std::array<double, 3>& proposed,
                                     const std::array<double, 3>& baseline);

struct Distribution {
  double mean, median, p95, worst;
};
// Percentile bootstrap confidence interval of a sample's median: `resamples` resamples with
// replacement drawn from a generator seeded with `seed` (reproducible), the (1 - level)/2 and
// (1 + level)/2 percentiles of their medians. NaN for an empty sample.
struct Interval {
  double low, high;
};
Interval BootstrapMedianCi(const std::vector<double>& values, double level, int resamples,
                           std::uint64_t seed);

// Linear-interpolated percentiles of a sample (worst = max).
Distribution Describe(std::vector<double> values);
double Percentile(std::vector<double> values, double fraction);

// The paper's published single-run figures (section V.C), for the side-by-side table.
struct PaperFigures {
  static constexpr std::array<double, 3> kProposedSigmaDeg{0.45, 0.31, 0.26};
  static constexpr std::array<double, 3> kBaselineSigmaDeg{0.77, 0.59, 0.51};
  static constexpr std::array<double, 3> kImprovementPct{41.56, 47.46, 49.02};
};

}  // namespace hgv::bench
