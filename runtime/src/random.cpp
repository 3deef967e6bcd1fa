// The Gaussian draw of Rng: the ziggurat method of Marsaglia and Tsang ("The Ziggurat Method
// for Generating Random Variables", J. Stat. Software 5(8), 2000) with 128 layers of equal
// area under the half normal density exp(-x^2 / 2). A draw picks a layer and a point across
// it; inside the layer's rectangle under the next layer up (98.8% of draws) the point is the
// value, else it is accepted under the curve (a wedge) or taken from the tail beyond r.
// Unlike the paper's 32-bit version, the layer and the value come from disjoint bits of one
// 64-bit draw, which removes the correlation Doornik ("An Improved Ziggurat Method to
// Generate Normal Random Samples", 2005) found between them.
#include <cmath>

#include "somod/runtime/random.h"

namespace somod::runtime {

namespace {

constexpr int kLayers = 128;
constexpr double kTail = 3.442619855899;        // r: where the base layer's tail begins
constexpr double kArea = 9.91256303526217e-3;   // v: each layer's area
constexpr double kScale = 36028797018963968.0;  // 2^55: the draw's value bits, signed

detail::ZigguratLayers layers() {
  detail::ZigguratLayers t{};
  double x = kTail, previous = kTail;
  const double q = kArea / std::exp(-0.5 * x * x);
  t.k[0] = (x / q) * kScale;
  t.k[1] = 0.0;
  t.w[0] = q / kScale;
  t.w[kLayers - 1] = x / kScale;
  t.f[0] = 1.0;
  t.f[kLayers - 1] = std::exp(-0.5 * x * x);
  for (int i = kLayers - 2; i >= 1; --i) {
    x = std::sqrt(-2.0 * std::log(kArea / x + std::exp(-0.5 * x * x)));
    t.k[i + 1] = (x / previous) * kScale;
    previous = x;
    t.f[i] = std::exp(-0.5 * x * x);
    t.w[i] = x / kScale;
  }
  return t;
}

// Uniform in (0, 1]: for logarithms.
double positive(Rng& rng) {
  return 1.0 - rng.uniform();
}

}  // namespace

namespace detail {
const ZigguratLayers kZiggurat = layers();
}  // namespace detail

double Rng::normalBeyond(std::uint64_t bits, double x) {
  const detail::ZigguratLayers& t = detail::kZiggurat;
  for (;;) {
    // bits, of value x, are outside their layer's rectangle.
    const auto layer = static_cast<std::size_t>(bits & (kLayers - 1));
    if (layer == 0) {
      // The tail beyond r (Marsaglia 1964): exponentials accepted under the normal's tail.
      double dx = 0.0, dy = 0.0;
      do {
        dx = -std::log(positive(*this)) / kTail;
        dy = -std::log(positive(*this));
      } while (dy + dy < dx * dx);
      return x > 0 ? kTail + dx : -kTail - dx;
    }
    // The wedge between the layer's rectangle and the curve.
    if (t.f[layer] + uniform() * (t.f[layer - 1] - t.f[layer]) < std::exp(-0.5 * x * x)) return x;
    bits = next();
    if (inRectangle(bits, x)) return x;
  }
}

}  // namespace somod::runtime
