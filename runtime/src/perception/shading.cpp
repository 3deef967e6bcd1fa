#include "shading.h"

#include <cmath>

namespace somod::runtime::detail {

namespace {

// x^s, x in [0, 1]. Materials' exponents are whole numbers (8, 16, 48 in the samples): for
// those, repeated squaring (at most a dozen multiplications) instead of pow's exp and log, the
// costliest step of a shaded pixel; the result differs from pow's in the last bits of a double
// at most, far below the float a retina keeps.
double specularPower(double x, double s) {
  constexpr double kLargest = 4096;  // whole exponents up to this are squared out
  if (s >= 1 && s <= kLargest && s == std::floor(s)) {
    auto n = static_cast<unsigned>(s);
    double result = 1.0, base = x;
    while (true) {
      if ((n & 1U) != 0) result *= base;
      n >>= 1U;
      if (n == 0) return result;
      base *= base;
    }
  }
  return std::pow(x, s);
}

}  // namespace

double phong(const std::vector<formats::Light>& lights, double ambient, const formats::Material& m,
             const Vec3& point, const Vec3& normalIn, const Vec3& toViewer) {
  // Surfaces are two-sided: a normal facing away from the viewer is turned round.
  const Vec3 n = normalIn.dot(toViewer) < 0 ? Vec3(-normalIn) : normalIn;
  Vec3 rgb = m.ambient * ambient * m.color;
  auto light = [&](const Vec3& position, const Vec3& colour, double intensity) {
    const Vec3 l = (position - point).normalized();
    const double diffuse = n.dot(l);
    if (diffuse <= 0) return;
    const Vec3 r = 2.0 * diffuse * n - l;
    // pow(0, s) is 0 for a positive exponent: no highlight to work out when the reflection
    // turns away from the viewer (half the pixels).
    const double towards = r.dot(toViewer);
    const double specular =
        towards <= 0 && m.shininess > 0 ? 0.0 : specularPower(std::max(0.0, towards), m.shininess);
    rgb += intensity *
           (m.diffuse * diffuse * colour.cwiseProduct(m.color) + m.specular * specular * colour);
  };
  if (lights.empty()) {
    light(point + Vec3(0, 0, 3), Vec3::Ones(), 1.0);
  } else {
    for (const formats::Light& l : lights) light(l.position, l.color, l.intensity);
  }
  return 0.2126 * rgb.x() + 0.7152 * rgb.y() + 0.0722 * rgb.z();
}

}  // namespace somod::runtime::detail
