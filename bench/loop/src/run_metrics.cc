#include "hgv/loop/run_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "hgv/units.h"

namespace hgv::bench {

void SigmaAccumulator::Add(const Eigen::Vector3d& e) {
  sum_sq_ += e.cwiseProduct(e);
  ++n_;
}

std::array<double, 3> SigmaAccumulator::SigmaDeg() const {
  std::array<double, 3> s{};
  for (int i = 0; i < 3; ++i) {
    s[i] = n_ > 0 ? std::sqrt(sum_sq_[i] / n_) * kRadToDeg : 0.0;
  }
  return s;
}

void RmsErrorAccumulator::Add(const Eigen::Vector3d& estimate, const Eigen::Vector3d& truth) {
  const Eigen::Vector3d e = estimate - truth;
  sum_sq_ += e.cwiseProduct(e);
  ++n_;
}

std::array<double, 3> RmsErrorAccumulator::Rms() const {
  std::array<double, 3> r{};
  for (int i = 0; i < 3; ++i) r[i] = n_ > 0 ? std::sqrt(sum_sq_[i] / n_) : 0.0;
  return r;
}

void ChatterAccumulator::Add(const Eigen::Vector3d& u) {
  if (started_) {
    const Eigen::Vector3d d = u - previous_;
    sum_sq_ += d.cwiseProduct(d);
    sum_abs_ += d.cwiseAbs();
    ++differences_;
  }
  previous_ = u;
  started_ = true;
}

std::array<double, 3> ChatterAccumulator::RmsStepDeg() const {
  std::array<double, 3> r{};
  for (int i = 0; i < 3; ++i)
    r[i] = differences_ > 0 ? std::sqrt(sum_sq_[i] / differences_) * kRadToDeg : 0.0;
  return r;
}

std::array<double, 3> ChatterAccumulator::TotalVariationDegps(double duration_s) const {
  std::array<double, 3> r{};
  for (int i = 0; i < 3; ++i) r[i] = duration_s > 0.0 ? sum_abs_[i] * kRadToDeg / duration_s : 0.0;
  return r;
}

std::array<double, 3> ImprovementPct(const std::array<double, 3>& proposed,
                                     const std::array<double, 3>& baseline) {
  std::array<double, 3> pct{};
  for (int i = 0; i < 3; ++i) {
    pct[i] = baseline[i] > 0.0 ? 100.0 * (1.0 - proposed[i] / baseline[i])
                               : std::numeric_limits<double>::quiet_NaN();
  }
  return pct;
}

double Percentile(std::vector<double> v, double fraction) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double pos = fraction * (v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}

Interval BootstrapMedianCi(const std::vector<double>& v, double level, int resamples,
                           std::uint64_t seed) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (v.empty() || resamples < 1) return {nan, nan};
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, v.size() - 1);
  std::vector<double> resample(v.size()), medians(static_cast<std::size_t>(resamples));
  for (double& m : medians) {
    for (double& x : resample) x = v[pick(rng)];
    m = Percentile(resample, 0.5);
  }
  return {Percentile(medians, 0.5 * (1.0 - level)), Percentile(medians, 0.5 * (1.0 + level))};
}

Distribution Describe(std::vector<double> v) {
  if (v.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan, nan};
  }
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  return {mean, Percentile(v, 0.5), Percentile(v, 0.95), *std::max_element(v.begin(), v.end())};
}

}  // namespace hgv::bench
