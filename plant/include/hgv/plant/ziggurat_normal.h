#pragma once
// Standard normal deviates by the ziggurat method (Marsaglia and Tsang, "The ziggurat method for
// generating random variables", J. Stat. Software 5(8), 2000), in Doornik's form ("An improved
// ziggurat method to generate normal random samples", 2005): 256 layers of equal area under
// f(x) = exp(-x^2/2), the base layer holding the tail beyond r.
//
// Why not std::normal_distribution: its algorithm is the standard library's choice (libstdc++'s
// polar method needs a log and a sqrt per pair and rejects 21 % of pairs), so the same seed gives
// other numbers under another library, and it took 12 % of a model-in-the-loop run (10 draws per
// step). Here 99 % of draws cost one 64-bit word, one multiply and one compare, and the sequence
// depends only on the engine and this file.

#include <array>
#include <cstdint>
#include <random>

namespace hgv::plant {

class ZigguratNormal {
 public:
  static constexpr int kLayers = 256;
  // Marsaglia and Tsang's constants for 256 layers: the base layer's right edge r and the area
  // v of each layer (rectangle plus, for the base, the tail).
  static constexpr double kR = 3.6541528853610088;
  static constexpr double kV = 4.92867323399e-3;

  ZigguratNormal();
  // One N(0, 1) deviate; draws one word from `rng` in 99 % of calls.
  double operator()(std::mt19937_64& rng) const;

  // Layer edges x_0 > x_1 = r > ... > x_255 > x_256 = 0 (x_0 = v / f(r), the base's virtual
  // width): exposed so that tests can check the equal-area construction.
  const std::array<double, kLayers + 1>& edges() const { return x_; }

 private:
  double Tail(std::mt19937_64& rng, bool negative) const;
  double Wedge(std::mt19937_64& rng, int layer, double x) const;

  std::array<double, kLayers + 1> x_{};
  std::array<double, kLayers> ratio_{};  // x_{i+1} / x_i: |u| below it is inside layer i's core
};

}  // namespace hgv::plant
