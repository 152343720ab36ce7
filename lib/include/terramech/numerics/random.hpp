#pragma once
/// @file random.hpp
/// The terrain generator's random numbers, defined here to the bit so that the same seed and
/// options give the same terrain on every machine and standard library:
/// - the engine is `std::mt19937_64` (its output sequence is fixed by the C++ standard),
///   seeded with SplitMix64(seed, stream) so that the fBm, the craters, the rocks and the soil
///   noise each have their own stream (changing the rocks does not move the craters);
/// - a uniform deviate in [0, 1) is the top 53 bits of one output times 2^-53;
/// - a normal deviate is Box-Muller (Box and Muller 1958) on two uniform deviates;
/// - a Poisson count of mean m is the number of unit-rate exponential gaps (-ln(1 - u)) that
///   fit in m.
/// std:: distributions are not used: their algorithms differ between standard libraries.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <utility>

namespace terramech {

/// The streams of one terrain seed.
enum class TerrainStream : std::uint64_t { fbm = 1, craters = 2, rocks = 3, soil = 4 };

/// A documented pseudo-random source for terrain (see the file comment).
class TerrainRandom {
 public:
  /// The generator of stream `stream` of seed `seed`.
  TerrainRandom(std::uint64_t seed, TerrainStream stream)
      : engine_(splitmix64(seed ^ splitmix64(static_cast<std::uint64_t>(stream)))) {}

  /// A uniform deviate in [0, 1).
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// A uniform deviate in [a, b).
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  /// A standard normal deviate (Box-Muller, cosine branch).
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  /// Two independent standard normal deviates (Box-Muller, both branches): r cos t, r sin t.
  std::pair<double, double> normal_pair() {
    const double r = std::sqrt(-2.0 * std::log(1.0 - uniform()));
    const double t = 2.0 * std::numbers::pi * uniform();
    return {r * std::cos(t), r * std::sin(t)};
  }
  /// A Poisson deviate of mean `mean` >= 0, counted in unit-rate exponential gaps; O(mean).
  std::uint64_t poisson(double mean) {
    std::uint64_t n = 0;
    double t = -std::log(1.0 - uniform());
    while (t <= mean) {
      ++n;
      t += -std::log(1.0 - uniform());
    }
    return n;
  }

  /// SplitMix64 (Steele, Lea and Flood 2014), the seed mixer.
  static constexpr std::uint64_t splitmix64(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace terramech
