#include "hgv/plant/ziggurat_normal.h"

#include <cmath>

namespace hgv::plant {
namespace {

double Density(double x) { return std::exp(-0.5 * x * x); }

// Uniform on (0, 1), never 0 (the tail takes its log), from the top 53 bits of one word.
double OpenUniform(std::mt19937_64& rng) {
  return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53;
}

}  // namespace

ZigguratNormal::ZigguratNormal() {
  // Each layer i >= 1 is the rectangle [0, x_i] x [f(x_i), f(x_{i+1})] of area v, so
  // x_{i+1} = f^-1(v / x_i + f(x_i)); the base's width v / f(r) makes it a rectangle of area v too.
  double f = Density(kR);
  x_[0] = kV / f;
  x_[1] = kR;
  for (int i = 2; i < kLayers; ++i) {
    x_[i] = std::sqrt(-2.0 * std::log(kV / x_[i - 1] + f));
    f = Density(x_[i]);
  }
  x_[kLayers] = 0.0;
  for (int i = 0; i < kLayers; ++i) ratio_[i] = x_[i + 1] / x_[i];
}

double ZigguratNormal::operator()(std::mt19937_64& rng) const {
  for (;;) {
    // Layer from the low 8 bits, the signed abscissa from the top 53: independent bits of one word.
    const std::uint64_t word = rng();
    const int layer = static_cast<int>(word & 0xFF);
    const double u = 2.0 * (static_cast<double>(word >> 11) * 0x1.0p-53) - 1.0;  // [-1, 1)
    if (std::fabs(u) < ratio_[layer]) return u * x_[layer];  // inside the layer's core
    if (layer == 0) return Tail(rng, u < 0.0);
    const double x = u * x_[layer];
    if (Wedge(rng, layer, x) > 0.0) return x;
  }
}

// Marsaglia's tail method: x = -ln(U1)/r, accepted when -2 ln(U2) > x^2, gives r + x with the
// density of the normal beyond r.
double ZigguratNormal::Tail(std::mt19937_64& rng, bool negative) const {
  double x = 0.0, y = 0.0;
  do {
    x = std::log(OpenUniform(rng)) / kR;
    y = std::log(OpenUniform(rng));
  } while (-2.0 * y < x * x);
  return negative ? x - kR : kR - x;
}

// The wedge between the layer's core and the curve: a point uniform in the layer's rectangle
// outside the core lies under f when f(x_{i+1}) + U (f(x_i) - f(x_{i+1})) < f(x), written relative
// to f(x) so that no density is rounded to 0. A positive value accepts.
double ZigguratNormal::Wedge(std::mt19937_64& rng, int layer, double x) const {
  const double top = std::exp(-0.5 * (x_[layer] * x_[layer] - x * x));        // f(x_i)/f(x)
  const double bottom = std::exp(-0.5 * (x_[layer + 1] * x_[layer + 1] - x * x));  // f(x_{i+1})/f(x)
  const double uniform = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return 1.0 - (bottom + uniform * (top - bottom));
}

}  // namespace hgv::plant
