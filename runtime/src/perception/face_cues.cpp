#include "face_cues.h"

#include <algorithm>
#include <cmath>

namespace somod::runtime::detail {

namespace {

constexpr int kTopSamples = 12;

// Least-squares residual of a polynomial of degree 0, 1 or 2 through v[i0, i1).
double residual(const std::vector<double>& v, std::size_t i0, std::size_t i1, int degree) {
  const std::size_t n = i1 - i0;
  if (n <= static_cast<std::size_t>(degree) + 1) return 0.0;
  // Normal equations on t = i - centre, solved by Cramer's rule (3 x 3 at most).
  const double c = 0.5 * static_cast<double>(i0 + i1 - 1);
  double s[5] = {0, 0, 0, 0, 0}, b[3] = {0, 0, 0}, yy = 0;
  for (std::size_t i = i0; i < i1; ++i) {
    const double t = static_cast<double>(i) - c, y = v[i];
    double p = 1;
    for (int k = 0; k < 5; ++k, p *= t) s[k] += p;
    b[0] += y;
    b[1] += t * y;
    b[2] += t * t * y;
    yy += y * y;
  }
  double coef[3] = {0, 0, 0};
  if (degree == 0) {
    coef[0] = b[0] / s[0];
  } else if (degree == 1) {
    coef[0] = b[0] / s[0];
    coef[1] = s[2] > 0 ? b[1] / s[2] : 0;  // t is centred: s[1] = 0
  } else {
    // [s0 0 s2; 0 s2 0; s2 0 s4] a = b
    const double det = s[0] * s[4] - s[2] * s[2];
    coef[1] = s[2] > 0 ? b[1] / s[2] : 0;
    if (std::abs(det) > 1e-12) {
      coef[0] = (b[0] * s[4] - s[2] * b[2]) / det;
      coef[2] = (s[0] * b[2] - s[2] * b[0]) / det;
    } else {
      coef[0] = b[0] / s[0];
    }
  }
  // Residual = yy - 2 a.b + a' S a.
  const double fit = coef[0] * b[0] + coef[1] * b[1] + coef[2] * b[2];
  const double quad = coef[0] * coef[0] * s[0] + coef[1] * coef[1] * s[2] +
                      coef[2] * coef[2] * s[4] + 2 * coef[0] * coef[2] * s[2];
  return std::max(0.0, yy - 2 * fit + quad);
}

// Least-squares residuals of straight lines through any range of one profile, each in
// constant time from prefix sums (the best split into two lines tries every cut).
class LineFits {
 public:
  explicit LineFits(const std::vector<double>& v) : sums_(v.size() + 1) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double t = static_cast<double>(i), y = v[i];
      const Sums& a = sums_[i];
      sums_[i + 1] = {a.t + t, a.tt + t * t, a.y + y, a.ty + t * y, a.yy + y * y};
    }
  }
  /// The residual of the line through v[i0, i1), as residual(v, i0, i1, 1) gives it.
  double residual(std::size_t i0, std::size_t i1) const {
    const std::size_t count = i1 - i0;
    if (count <= 2) return 0.0;
    const Sums& a = sums_[i0];
    const Sums& b = sums_[i1];
    const double n = static_cast<double>(count), c = 0.5 * static_cast<double>(i0 + i1 - 1);
    const double sy = b.y - a.y, yy = b.yy - a.yy;
    // Centred on t = i - c: the sums of t^2 and t * y.
    const double stt = (b.tt - a.tt) - 2 * c * (b.t - a.t) + n * c * c;
    const double sty = (b.ty - a.ty) - c * sy;
    const double fit = sy * sy / n + (stt > 0 ? sty * sty / stt : 0.0);
    return std::max(0.0, yy - fit);
  }

 private:
  struct Sums {
    double t = 0, tt = 0, y = 0, ty = 0, yy = 0;
  };
  std::vector<Sums> sums_;
};

// The value at x of the line fitted through v[i0, i1).
double lineAt(const std::vector<double>& v, std::size_t i0, std::size_t i1, double x) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(i1 - i0);
  for (std::size_t i = i0; i < i1; ++i) {
    const double t = static_cast<double>(i);
    sx += t;
    sy += v[i];
    sxx += t * t;
    sxy += t * v[i];
  }
  const double d = n * sxx - sx * sx;
  const double slope = std::abs(d) > 1e-12 ? (n * sxy - sx * sy) / d : 0.0;
  return sy / n + slope * (x - sx / n);
}

// Of an outline y(x) (rows, down positive; `sign` -1 for the top outline so that a peak counts
// positive), how far it bulges beyond the chord between its ends and where, relative to the
// region's height and width, and how much better two straight lines fit it than one (a
// corner) against a quadratic (a smooth arc).
void outlineCues(std::vector<double> v, double sign, double height, std::vector<float>& out) {
  const std::size_t n = v.size();
  if (n < 6) {
    out.insert(out.end(), 4, 0.0f);
    return;
  }
  for (double& y : v) y *= sign / height;
  double bulge = -1e9;
  std::size_t at = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(n - 1);
    const double d = v[i] - ((1 - t) * v.front() + t * v.back());
    if (d > bulge) {
      bulge = d;
      at = i;
    }
  }
  const double floor = 1e-3 * static_cast<double>(n);
  const double quadratic = residual(v, 0, n, 2);
  double twoLines = quadratic;
  const LineFits lines(v);
  for (std::size_t c = 3; c + 3 <= n; ++c)
    twoLines = std::min(twoLines, lines.residual(0, c) + lines.residual(c, n));
  out.push_back(static_cast<float>(bulge));
  out.push_back(static_cast<float>(static_cast<double>(at) / static_cast<double>(n - 1)));
  out.push_back(static_cast<float>(std::log((twoLines + floor) / (quadratic + floor))));
  out.push_back(static_cast<float>(std::log((residual(v, 0, n, 1) + floor) / (quadratic + floor))));
}

}  // namespace

int faceCueCount() {
  return 7 + 2 * kTopSamples + 9;
}

void faceCues(const Foveal& f, int x0, int x1, int top, int bottom, std::vector<float>& out) {
  const RetinaImage& p = f.patch;
  auto inMask = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < p.width && y < p.height &&
           f.mask[static_cast<std::size_t>(y * p.width + x)] != 0;
  };
  double mean = 0;
  int count = 0;
  for (int y = top; y <= bottom; ++y)
    for (int x = x0; x <= x1; ++x)
      if (inMask(x, y)) {
        mean += p.at(x, y);
        ++count;
      }
  mean = count ? mean / count : 1.0;
  const double unit = 1.0 / std::max(mean, 0.02);
  // The side profile over the middle rows, in units of the region's mean grey level.
  const int h = bottom - top + 1;
  const int r0 = top + h * 3 / 10, r1 = std::max(r0 + 1, bottom + 1 - h / 10);
  std::vector<double> side;
  for (int x = x0; x <= x1; ++x) {
    double s = 0;
    int n = 0;
    for (int y = r0; y < r1; ++y)
      if (inMask(x, y)) {
        s += p.at(x, y);
        ++n;
      }
    if (n > 0) side.push_back(s / n * unit);
  }
  const std::size_t n = side.size();
  if (n >= 6) {
    const double floor = 2e-4 * static_cast<double>(n);  // about the noise left after averaging
    const double line = residual(side, 0, n, 1), quadratic = residual(side, 0, n, 2);
    double twoLines = 1e18;
    std::size_t cut = n / 2;
    const LineFits lines(side);
    for (std::size_t c = 3; c + 3 <= n; ++c) {
      const double r = lines.residual(0, c) + lines.residual(c, n);
      if (r < twoLines) {
        twoLines = r;
        cut = c;
      }
    }
    if (twoLines > 1e17) twoLines = quadratic;
    const double jump = std::abs(lineAt(side, 0, cut, static_cast<double>(cut) - 0.5) -
                                 lineAt(side, cut, n, static_cast<double>(cut) - 0.5));
    double steepest = 0, steps = 0;
    for (std::size_t i = 1; i < n; ++i) {
      const double d = std::abs(side[i] - side[i - 1]);
      steepest = std::max(steepest, d);
      steps += d;
    }
    out.push_back(static_cast<float>(std::log((twoLines + floor) / (quadratic + floor))));
    out.push_back(static_cast<float>(std::log((quadratic + floor) / (line + floor))));
    out.push_back(static_cast<float>(std::log((twoLines + floor) / (line + floor))));
    out.push_back(static_cast<float>((static_cast<double>(cut) - 0.5) / static_cast<double>(n)));
    out.push_back(static_cast<float>(jump));
    out.push_back(static_cast<float>(steepest / (steps / static_cast<double>(n - 1) + 0.01)));
    out.push_back(static_cast<float>(std::sqrt(line / static_cast<double>(n))));
  } else {
    out.insert(out.end(), 7, 0.0f);
  }
  // The top and bottom outlines column by column: a box's or prism's corners, a cylinder's
  // elliptic arcs. Seen from above, two side faces give a V at the bottom, one face a straight
  // edge; a box's top then peaks at its back corner where a prism's runs straight, and the other
  // way round.
  {
    std::vector<double> upper, lower;
    for (int x = x0; x <= x1; ++x) {
      int a = -1, b = -1;
      for (int y = top; y <= bottom; ++y)
        if (inMask(x, y)) {
          if (a < 0) a = y;
          b = y;
        }
      if (a < 0) continue;
      upper.push_back(a);
      lower.push_back(b);
    }
    const std::size_t first = out.size();
    outlineCues(upper, -1.0, h, out);
    outlineCues(lower, 1.0, h, out);
    out.push_back(out[first] * out[first + 4]);
  }
  // The lower edge of the top face: in each column, the strongest vertical step in the upper
  // part of the region (averaged over three columns), its row and signed strength.
  for (int k = 0; k < kTopSamples; ++k) {
    const int x =
        x0 + static_cast<int>(std::lround(static_cast<double>(k) * (x1 - x0) / (kTopSamples - 1)));
    int columnTop = -1;
    for (int y = top; y <= bottom && columnTop < 0; ++y)
      if (inMask(x, y)) columnTop = y;
    double best = 0;
    int bestRow = -1;
    if (columnTop >= 0)
      for (int y = columnTop; y < std::min(bottom, columnTop + h * 6 / 10); ++y) {
        double g = 0;
        int m = 0;
        for (int dx = -1; dx <= 1; ++dx)
          if (inMask(x + dx, y) && inMask(x + dx, y + 1)) {
            g += p.at(x + dx, y + 1) - p.at(x + dx, y);
            ++m;
          }
        if (m > 0 && std::abs(g / m) > std::abs(best)) {
          best = g / m;
          bestRow = y;
        }
      }
    const double hh = std::max(1, bottom - top);
    out.push_back(bestRow < 0 ? 0.0f : static_cast<float>((bestRow + 0.5 - top) / hh));
    out.push_back(static_cast<float>(best * unit));
  }
}

}  // namespace somod::runtime::detail
