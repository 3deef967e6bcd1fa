// The run's random numbers: one independent, reproducible stream per agent and tick, so a
// seed gives the same run whatever the number of threads.
#pragma once

#include <cstdint>

#include "somod/runtime/export.h"

namespace somod::runtime {

namespace detail {
/// The ziggurat's layers (runtime/src/random.cpp): a draw whose value bits are below k[layer]
/// in magnitude is inside the layer's rectangle, and w[layer] scales them to x.
struct ZigguratLayers {
  double k[128];
  double w[128];
  double f[128];  ///< the density exp(-x^2 / 2) at each layer's edge
};
SOMOD_RUNTIME_EXPORT extern const ZigguratLayers kZiggurat;
}  // namespace detail

/// A small counter-based generator (splitmix64) with uniform and Gaussian draws.
class SOMOD_RUNTIME_EXPORT Rng {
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
  /// Standard normal, by the ziggurat method (Marsaglia and Tsang 2000, 128 layers): one
  /// 64-bit draw per value nearly always (98.8%), the layer from its low 7 bits and the value
  /// from its top 56, disjoint bits (Doornik 2005); further draws only in a layer's wedge or
  /// the tail beyond 3.44. The rectangle's case is inline; the others are normalBeyond().
  double normal() {
    const std::uint64_t bits = next();
    double x = 0.0;
    return inRectangle(bits, x) ? x : normalBeyond(bits, x);
  }

 private:
  // Whether a draw falls inside its layer's rectangle; x is its value either way (the layer
  // from its low 7 bits, the value from bits 8 to 63, signed).
  static bool inRectangle(std::uint64_t bits, double& x) {
    const std::uint64_t layer = bits & 127U;
    const double v = static_cast<double>(static_cast<std::int64_t>(bits) >> 8);
    x = v * detail::kZiggurat.w[layer];
    return (v < 0 ? -v : v) < detail::kZiggurat.k[layer];
  }
  // normal() for a draw outside its layer's rectangle, of value x: the wedge or the tail, else
  // new draws.
  double normalBeyond(std::uint64_t bits, double x);
  std::uint64_t state_;
};

}  // namespace somod::runtime
