// The run's random numbers: one independent, reproducible stream per agent and tick, so a
// seed gives the same run whatever the number of threads.
#pragma once

#include <cmath>
#include <cstdint>

namespace somod::runtime {

/// A small counter-based generator (splitmix64) with uniform and Gaussian draws.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  /// The stream of one agent (or object, with a distinct stream id) at one tick.
  static Rng stream(std::uint64_t seed, std::int64_t tick, std::uint64_t id) {
    Rng r(seed ^ 0x9E3779B97F4A7C15ULL);
    r.state_ = r.next() ^ (static_cast<std::uint64_t>(tick) * 0xD1B54A32D192ED03ULL);
    r.state_ = r.next() ^ (id * 0xABC98388FB8FAC03ULL);
    return r;
  }
  /// 64 random bits.
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }
  /// Standard normal (Box–Muller; the second value is kept for the next call).
  double normal() {
    if (hasSpare_) {
      hasSpare_ = false;
      return spare_;
    }
    double u = 0.0;
    do u = uniform();
    while (u <= 0.0);
    const double v = uniform();
    const double r = std::sqrt(-2.0 * std::log(u));
    spare_ = r * std::sin(2.0 * M_PI * v);
    hasSpare_ = true;
    return r * std::cos(2.0 * M_PI * v);
  }

 private:
  std::uint64_t state_;
  double spare_ = 0.0;
  bool hasSpare_ = false;
};

}  // namespace somod::runtime
