// strip_profile: the paper's own case, the region in focus classified from its 1D retinal
// pattern. It reads the left overview strip and the overview's depths as they are (no
// saccade, no ray beyond the two overview strips): the region's width in metres, its grey
// levels across it, the responses of Gaussian derivatives of order 1 and 2 at three levels of
// a Gaussian pyramid of the strip, its depth across it from the two strips' disparity (a
// round section bulges towards the eyes, a face is straight, a corner comes to a point), its
// inner grey-level edges and its contrast with what is beside it. perception.md, "Features".
#include <Eigen/Cholesky>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "foveal.h"

namespace somod::runtime::detail {
namespace {

constexpr int kShadeSamples = 16;    // grey levels across the region
constexpr int kLevels = 3;           // of the Gaussian pyramid
constexpr int kResponseSamples = 6;  // of each derivative response, per level
constexpr int kDepthBins = 8;        // of the depth profile
constexpr double kEdgeStep = 0.08;   // grey level between neighbours that is an inner edge
constexpr int kKernel = 5;           // pixels of the pyramid's and the derivatives' kernels
constexpr int kCrop = 16;  // pixels of the strip each side of the region that are filtered

struct Span {
  int a = -1, b = -1;  // first and last column of the mask in the row
  int count() const { return b - a + 1; }
};

Span spanOf(const Foveal& f, int y) {
  Span s;
  for (int x = 0; x < f.patch.width; ++x)
    if (f.mask[static_cast<std::size_t>(y * f.patch.width + x)]) {
      if (s.a < 0) s.a = x;
      s.b = x;
    }
  return s;
}

// The 5-tap kernels, made once by OpenCV: the Gaussian (order 0) and its derivatives of order
// 1 and 2.
const std::vector<float>& kernel(int order) {
  static const std::vector<std::vector<float>> kernels = [] {
    std::vector<std::vector<float>> out;
    const cv::Mat g = cv::getGaussianKernel(kKernel, -1, CV_32F);
    out.emplace_back(g.begin<float>(), g.end<float>());
    for (int o = 1; o <= 2; ++o) {
      cv::Mat kx, ky;
      cv::getDerivKernels(kx, ky, o, 0, kKernel, true, CV_32F);
      out.emplace_back(kx.begin<float>(), kx.end<float>());
    }
    return out;
  }();
  return kernels[static_cast<std::size_t>(order)];
}

// The kernel's response at pixel x of the row, reflected at its ends as OpenCV's
// BORDER_REFLECT_101 does. Only a few pixels of each level are sampled, so no whole-row filter.
float response(const std::vector<float>& row, const std::vector<float>& k, int x) {
  const int n = static_cast<int>(row.size()), half = static_cast<int>(k.size()) / 2;
  float sum = 0;
  for (int i = 0; i < static_cast<int>(k.size()); ++i) {
    int at = x + i - half;
    while (n > 1 && (at < 0 || at >= n)) at = at < 0 ? -at : 2 * (n - 1) - at;
    sum += k[static_cast<std::size_t>(i)] * row[static_cast<std::size_t>(n > 1 ? at : 0)];
  }
  return sum;
}

// Levels of a Gaussian pyramid of one row: each the last blurred by the Gaussian and taken
// every other pixel.
std::vector<std::vector<float>> pyramid(const float* row, int width) {
  std::vector<std::vector<float>> levels{std::vector<float>(row, row + width)};
  const std::vector<float>& gauss = kernel(0);
  for (int l = 1; l < kLevels; ++l) {
    const std::vector<float>& last = levels.back();
    std::vector<float> half((last.size() + 1) / 2);
    for (std::size_t x = 0; x < half.size(); ++x)
      half[x] = response(last, gauss, static_cast<int>(2 * x));
    levels.push_back(std::move(half));
  }
  return levels;
}

// Least squares z = c0 + c1 t + c2 t^2 over the points; false with fewer than 4.
bool quadraticFit(const std::vector<double>& t, const std::vector<double>& z, Vec3& c,
                  double& rms) {
  if (t.size() < 4) return false;
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Vec3 rhs = Vec3::Zero();
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Vec3 row(1.0, t[i], t[i] * t[i]);
    normal += row * row.transpose();
    rhs += row * z[i];
  }
  const Eigen::LDLT<Eigen::Matrix3d> solver(normal);
  if (solver.info() != Eigen::Success) return false;
  c = solver.solve(rhs);
  double sum = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double r = c[0] + c[1] * t[i] + c[2] * t[i] * t[i] - z[i];
    sum += r * r;
  }
  rms = std::sqrt(sum / static_cast<double>(t.size()));
  return c.allFinite();
}

class StripProfile : public FeatureExtractor {
 public:
  StripProfile() {
    manifest_.name = "strip_profile";
    manifest_.description =
        "width, grey levels, multi-resolution derivative responses and depth profile of the "
        "region read from the overview strips (no saccade, the paper's 1D pattern)";
    manifest_.parameters = {{"shade_samples", std::to_string(kShadeSamples)},
                            {"pyramid_levels", std::to_string(kLevels)},
                            {"depth_bins", std::to_string(kDepthBins)}};
    manifest_.outputSize =
        1 + kShadeSamples + 2 + kLevels * 2 * kResponseSamples + kDepthBins + 1 + 3 + 3 + 2 + 2;
    manifest_.foveal = false;
  }
  const ExtractorManifest& manifest() const override { return manifest_; }

  void extract(const Region& region, const Foveal& f, std::vector<float>& out) const override {
    out.clear();
    out.reserve(static_cast<std::size_t>(manifest_.outputSize));
    const RetinaImage& p = f.patch;
    const int y = p.height / 2;
    const Span s = spanOf(f, y);
    if (s.a < 0 || p.width < 2) {
      out.assign(static_cast<std::size_t>(manifest_.outputSize), 0.0f);
      return;
    }
    const int n = s.count();
    const double width = std::max(n * f.metresPerColumn, 1e-3);  // metres
    out.push_back(static_cast<float>(std::log(width)));
    // Grey levels across the region, and their mean and deviation.
    const double left = s.a - 0.5, right = s.b + 0.5;
    auto across = [&](double t) { return left + t * (right - left); };
    normalised([&](double t) { return lerpRow(p, y, across(t)); }, kShadeSamples, out);
    double mean = 0, var = 0;
    for (int x = s.a; x <= s.b; ++x) mean += p.at(x, y);
    mean /= n;
    for (int x = s.a; x <= s.b; ++x) var += (p.at(x, y) - mean) * (p.at(x, y) - mean);
    const double deviation = std::sqrt(var / n);
    out.push_back(static_cast<float>(mean));
    out.push_back(static_cast<float>(deviation));
    // Derivatives of order 1 and 2 at each pyramid level, relative to the grey levels' spread.
    // The pyramid of the strip around the region (kCrop pixels each side: all the responses
    // sampled within the region reach), not of the whole strip.
    const int lo = std::max(0, s.a - kCrop), hi = std::min(p.width, s.b + 1 + kCrop);
    const std::vector<std::vector<float>> levels =
        pyramid(p.intensity.data() + static_cast<std::size_t>(y) * p.width + lo, hi - lo);
    for (int l = 0; l < kLevels; ++l)
      for (int order = 1; order <= 2; ++order) {
        const std::vector<float>& level = levels[static_cast<std::size_t>(l)];
        const std::vector<float>& k = kernel(order);
        const double scale = 1.0 / ((deviation + 0.02) * (order == 1 ? 1 : 0.5));
        for (int i = 0; i < kResponseSamples; ++i) {
          const double x = (across((i + 0.5) / kResponseSamples) - lo) / (1 << l);
          const int xi = std::clamp(static_cast<int>(std::floor(x + 0.5)), 0,
                                    static_cast<int>(level.size()) - 1);
          out.push_back(static_cast<float>(response(level, k, xi) * scale));
        }
      }
    depthProfile(f, s, width, out);
    edges(p, s, y, deviation, out);
    // Contrast with the strip beside the region, and the regions' own flags.
    for (const int side : {-1, 1}) {
      const int inside = side < 0 ? s.a : s.b, outside = inside + 2 * side;
      const bool in = outside >= 0 && outside < p.width;
      out.push_back(static_cast<float>(in ? p.at(inside, y) - p.at(outside, y) : 0.0));
    }
    out.push_back(region.besideObject ? 1.0f : 0.0f);
    out.push_back(region.inset ? 1.0f : 0.0f);
  }

 private:
  // Depth across the region relative to its nearest bin, in widths of the region: the median
  // of each of kDepthBins bins (a bin without a match takes its neighbours' mean), the share of
  // matched pixels, and a parabola's slope, bulge and residual.
  static void depthProfile(const Foveal& f, const Span& s, double width, std::vector<float>& out) {
    const int n = s.count();
    std::vector<double> t, z;
    std::vector<double> bins(kDepthBins, std::numeric_limits<double>::quiet_NaN());
    std::vector<double> in;
    for (int k = 0; k < kDepthBins; ++k) {
      in.clear();
      for (int x = s.a + k * n / kDepthBins; x < s.a + (k + 1) * n / kDepthBins; ++x) {
        const float d = f.pixelDepth.empty() ? std::numeric_limits<float>::quiet_NaN()
                                             : f.pixelDepth[static_cast<std::size_t>(x)];
        if (std::isnan(d)) continue;
        in.push_back(d);
        t.push_back(n == 1 ? 0.0 : 2.0 * (x - s.a) / (n - 1) - 1.0);
        z.push_back(d);
      }
      if (in.empty()) continue;
      std::nth_element(in.begin(), in.begin() + static_cast<std::ptrdiff_t>(in.size() / 2),
                       in.end());
      bins[static_cast<std::size_t>(k)] = in[in.size() / 2];
    }
    double nearest = std::numeric_limits<double>::infinity();
    for (double b : bins)
      if (!std::isnan(b)) nearest = std::min(nearest, b);
    for (int k = 0; k < kDepthBins; ++k) {
      double b = bins[static_cast<std::size_t>(k)];
      if (std::isnan(b)) {
        double sum = 0;
        int count = 0;
        for (int j : {k - 1, k + 1})
          if (j >= 0 && j < kDepthBins && !std::isnan(bins[static_cast<std::size_t>(j)])) {
            sum += bins[static_cast<std::size_t>(j)];
            ++count;
          }
        b = count > 0 ? sum / count : nearest;
      }
      out.push_back(std::isfinite(nearest)
                        ? static_cast<float>(std::clamp((b - nearest) / width, -2.0, 2.0))
                        : 0.0f);
    }
    out.push_back(static_cast<float>(static_cast<double>(z.size()) / n));
    Vec3 c = Vec3::Zero();
    double rms = 0;
    if (quadraticFit(t, z, c, rms))
      for (double v : {c[1], c[2], rms})
        out.push_back(static_cast<float>(std::clamp(v / width, -2.0, 2.0)));
    else
      out.insert(out.end(), 3, 0.0f);
  }

  // Inner edges: how many neighbours differ by more than kEdgeStep, where the largest step is
  // (0 to 1 across the region; 0.5 without one) and its signed size relative to the spread.
  static void edges(const RetinaImage& p, const Span& s, int y, double deviation,
                    std::vector<float>& out) {
    int count = 0, at = -1;
    double largest = 0;
    for (int x = s.a + 1; x <= s.b; ++x) {
      const double step = p.at(x, y) - p.at(x - 1, y);
      if (std::abs(step) > kEdgeStep) ++count;
      if (std::abs(step) > std::abs(largest)) {
        largest = step;
        at = x;
      }
    }
    out.push_back(static_cast<float>(count) / static_cast<float>(std::max(1, s.count() - 1)));
    out.push_back(at < 0 ? 0.5f : static_cast<float>(at - s.a) / static_cast<float>(s.count()));
    out.push_back(static_cast<float>(largest / (deviation + 0.02)));
  }

  ExtractorManifest manifest_;
};

}  // namespace

std::unique_ptr<FeatureExtractor> makeStripProfile() {
  return std::make_unique<StripProfile>();
}

}  // namespace somod::runtime::detail
