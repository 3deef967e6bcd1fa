// The extractor factory and the built-in extractors.
//
// shape_profile: scale, silhouette and shading of the region in focus, at several
//   resolutions: its physical height and width (from stereo depth), the width profile from
//   bottom to top, grey-level profiles across it at three heights and along its middle,
//   responses of Gaussian derivatives of order 1 and 2 and of the Laplacian at three levels
//   of a Gaussian pyramid, and a coarse view of the patch.
// patch: the foveal patch itself at the coarsest pyramid level plus the physical size; a
//   baseline that learns from raw pixels.
// strip_profile (strip_features.cpp): the region read from the overview strips, no saccade.
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <functional>
#include <map>

#include "face_cues.h"
#include "foveal.h"
#include "somod/runtime/features.h"

namespace somod::runtime {

FeatureExtractor::~FeatureExtractor() = default;

namespace detail {

// Samples a function of t in [0, 1] at n points, then removes its mean and scales it.
void normalised(const std::function<double(double)>& f, int n, std::vector<float>& out) {
  std::vector<double> v(static_cast<std::size_t>(n));
  double mean = 0;
  for (int i = 0; i < n; ++i)
    mean += v[static_cast<std::size_t>(i)] = f(n == 1 ? 0.5 : static_cast<double>(i) / (n - 1));
  mean /= n;
  double var = 0;
  for (double x : v) var += (x - mean) * (x - mean);
  const double scale = 1.0 / (std::sqrt(var / n) + 0.02);
  for (double x : v) out.push_back(static_cast<float>((x - mean) * scale));
}

double lerpRow(const RetinaImage& p, int y, double x) {
  const int x0 = std::clamp(static_cast<int>(std::floor(x)), 0, p.width - 1),
            x1 = std::min(x0 + 1, p.width - 1);
  const double t = x - std::floor(x);
  return (1 - t) * p.at(x0, y) + t * p.at(x1, y);
}

}  // namespace detail

namespace {

using detail::lerpRow;
using detail::normalised;

constexpr int kWidthSamples = 10;
constexpr int kShadeSamples = 8;
constexpr int kCoarseColumns = 6, kCoarseRows = 8;
constexpr int kGrid = 8;
constexpr int kSideSamples = 12;
constexpr int kContourSamples = 12;

struct Extent {
  int top = -1, bottom = -1;
  std::vector<int> left, right;  // per row, the mask's span; -1 when empty
  int maxWidth = 0;
};

Extent extent(const Foveal& f) {
  Extent e;
  const RetinaImage& p = f.patch;
  e.left.assign(static_cast<std::size_t>(p.height), -1);
  e.right.assign(static_cast<std::size_t>(p.height), -1);
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x)
      if (f.mask[static_cast<std::size_t>(y * p.width + x)]) {
        if (e.left[static_cast<std::size_t>(y)] < 0) e.left[static_cast<std::size_t>(y)] = x;
        e.right[static_cast<std::size_t>(y)] = x;
        if (e.top < 0) e.top = y;
        e.bottom = y;
      }
  for (int y = 0; y < p.height; ++y)
    if (e.left[static_cast<std::size_t>(y)] >= 0)
      e.maxWidth = std::max(e.maxWidth, e.right[static_cast<std::size_t>(y)] -
                                            e.left[static_cast<std::size_t>(y)] + 1);
  return e;
}

class ShapeProfile : public FeatureExtractor {
 public:
  ShapeProfile() {
    manifest_.name = "shape_profile";
    manifest_.description =
        "physical size, width profile, grey-level profiles and multi-resolution derivative "
        "responses of the region in focus";
    manifest_.parameters = {{"width_samples", std::to_string(kWidthSamples)},
                            {"shade_samples", std::to_string(kShadeSamples)},
                            {"pyramid_levels", "3"}};
    manifest_.outputSize = 5 + 2 * kWidthSamples + 4 * kShadeSamples + 9 + 2 +
                           kCoarseColumns * kCoarseRows + kGrid * kGrid + kSideSamples + 2 + 1 +
                           2 * kContourSamples + 1 + detail::faceCueCount();
  }
  const ExtractorManifest& manifest() const override { return manifest_; }

  void extract(const Region& region, const Foveal& f, std::vector<float>& out) const override {
    (void)region;
    out.clear();
    const RetinaImage& p = f.patch;
    const Extent e = extent(f);
    if (e.top < 0 || p.width < 2 || p.height < 2) {
      out.assign(static_cast<std::size_t>(manifest_.outputSize), 0.0f);
      return;
    }
    const double height = (e.bottom - e.top + 1) * f.metresPerRow;
    const double width = e.maxWidth * f.metresPerColumn;
    out.push_back(static_cast<float>(std::log(std::max(height, 1e-3))));
    out.push_back(static_cast<float>(std::log(std::max(width, 1e-3))));
    out.push_back(static_cast<float>(std::log(std::max(height, 1e-3) / std::max(width, 1e-3))));
    out.push_back(f.clippedTop ? 1.0f : 0.0f);
    out.push_back(f.clippedBottom ? 1.0f : 0.0f);
    // The outline from bottom (t = 0) to top (t = 1): each row's left and right edges about
    // the region's middle, relative to the widest row (a cone tapers, a prism's top comes to
    // a point, a sphere rounds).
    auto rowAt = [&](double t) {
      return std::clamp(static_cast<int>(std::lround(e.bottom - t * (e.bottom - e.top))), e.top,
                        e.bottom);
    };
    double centre = 0;
    int rows = 0;
    for (int y = e.top; y <= e.bottom; ++y)
      if (e.left[static_cast<std::size_t>(y)] >= 0) {
        centre +=
            0.5 * (e.left[static_cast<std::size_t>(y)] + e.right[static_cast<std::size_t>(y)]);
        ++rows;
      }
    centre /= std::max(rows, 1);
    for (int i = 0; i < kWidthSamples; ++i) {
      const int y = rowAt(kWidthSamples == 1 ? 0.5 : static_cast<double>(i) / (kWidthSamples - 1));
      const int l = e.left[static_cast<std::size_t>(y)];
      const double half = 0.5 * e.maxWidth;
      out.push_back(l < 0 ? 0.0f : static_cast<float>((centre - l + 0.5) / half));
      out.push_back(
          l < 0 ? 0.0f
                : static_cast<float>((e.right[static_cast<std::size_t>(y)] + 0.5 - centre) / half));
    }
    // Grey level across the region at three heights, and along its middle column.
    for (double h : {0.25, 0.5, 0.75}) {
      const int y = rowAt(h);
      const int l = std::max(e.left[static_cast<std::size_t>(y)], 0),
                r = std::max(e.right[static_cast<std::size_t>(y)], l);
      normalised([&](double t) { return lerpRow(p, y, l + t * (r - l)); }, kShadeSamples, out);
    }
    const int mid = (std::max(e.left[static_cast<std::size_t>(rowAt(0.5))], 0) +
                     std::max(e.right[static_cast<std::size_t>(rowAt(0.5))], 0)) /
                    2;
    normalised([&](double t) { return p.at(mid, rowAt(t)); }, kShadeSamples, out);
    // Derivative responses at three pyramid levels, within the region's bounding box.
    cv::Mat img(p.height, p.width, CV_32F, const_cast<float*>(p.intensity.data()));
    cv::Mat level = img(cv::Rect(0, std::max(e.top, 0), p.width, e.bottom - e.top + 1)).clone();
    double meanIntensity = cv::mean(level)[0], sd = 0;
    {
      cv::Scalar m, s;
      cv::meanStdDev(level, m, s);
      sd = s[0];
    }
    for (int l = 0; l < 3; ++l) {
      cv::Mat dx, dxx, lap;
      if (level.cols >= 3 && level.rows >= 1) {
        cv::Sobel(level, dx, CV_32F, 1, 0, 3);
        cv::Sobel(level, dxx, CV_32F, 2, 0, 3);
        cv::Laplacian(level, lap, CV_32F, level.rows >= 3 ? 3 : 1);
        out.push_back(static_cast<float>(cv::mean(cv::abs(dx))[0] / (meanIntensity + 0.05)));
        out.push_back(static_cast<float>(cv::mean(cv::abs(dxx))[0] / (meanIntensity + 0.05)));
        out.push_back(static_cast<float>(cv::mean(cv::abs(lap))[0] / (meanIntensity + 0.05)));
      } else {
        out.insert(out.end(), {0.0f, 0.0f, 0.0f});
      }
      if (level.cols >= 2 && level.rows >= 2) {
        cv::Mat down;
        cv::pyrDown(level, down);
        level = down;
      }
    }
    out.push_back(static_cast<float>(meanIntensity));
    out.push_back(static_cast<float>(sd));
    // A coarse view: the region's bounding box resampled, normalised.
    int x0 = p.width, x1 = 0;
    for (int y = e.top; y <= e.bottom; ++y)
      if (e.left[static_cast<std::size_t>(y)] >= 0) {
        x0 = std::min(x0, e.left[static_cast<std::size_t>(y)]);
        x1 = std::max(x1, e.right[static_cast<std::size_t>(y)]);
      }
    cv::Mat box = img(cv::Rect(x0, e.top, x1 - x0 + 1, e.bottom - e.top + 1)), small;
    cv::resize(box, small, cv::Size(kCoarseColumns, kCoarseRows), 0, 0, cv::INTER_AREA);
    cv::Scalar m, s;
    cv::meanStdDev(small, m, s);
    for (int y = 0; y < small.rows; ++y)
      for (int x = 0; x < small.cols; ++x)
        out.push_back(static_cast<float>((small.at<float>(y, x) - m[0]) / (s[0] + 0.02)));
    // The silhouette on an 8 x 8 grid of its bounding box (share of region pixels per cell).
    cv::Mat silhouette(p.height, p.width, CV_32F);
    for (int y = 0; y < p.height; ++y)
      for (int x = 0; x < p.width; ++x)
        silhouette.at<float>(y, x) =
            f.mask[static_cast<std::size_t>(y * p.width + x)] ? 1.0f : 0.0f;
    cv::Mat outline;
    cv::resize(silhouette(cv::Rect(x0, e.top, x1 - x0 + 1, e.bottom - e.top + 1)), outline,
               cv::Size(kGrid, kGrid), 0, 0, cv::INTER_AREA);
    for (int y = 0; y < kGrid; ++y)
      for (int x = 0; x < kGrid; ++x) out.push_back(outline.at<float>(y, x));
    // The sides' grey level across the region, averaged down the middle rows (where side faces
    // are): flat faces give steps, curved ones smooth slopes; averaging beats the noise.
    const int r0 = e.top + (e.bottom - e.top + 1) * 3 / 10,
              r1 = std::max(r0 + 1, e.bottom + 1 - (e.bottom - e.top + 1) / 10);
    std::vector<double> side(static_cast<std::size_t>(x1 - x0 + 1), 0.0);
    std::vector<int> count(side.size(), 0);
    for (int y = r0; y < r1; ++y)
      for (int x = x0; x <= x1; ++x)
        if (f.mask[static_cast<std::size_t>(y * p.width + x)]) {
          side[static_cast<std::size_t>(x - x0)] += p.at(x, y);
          ++count[static_cast<std::size_t>(x - x0)];
        }
    for (std::size_t i = 0; i < side.size(); ++i) side[i] = count[i] ? side[i] / count[i] : 0.0;
    normalised(
        [&](double t) {
          const double at = t * (static_cast<double>(side.size()) - 1);
          const std::size_t i = std::min(static_cast<std::size_t>(at), side.size() - 1),
                            j = std::min(i + 1, side.size() - 1);
          return (1 - (at - static_cast<double>(i))) * side[i] +
                 (at - static_cast<double>(i)) * side[j];
        },
        kSideSamples, out);
    double steepest = 0, bend = 0;
    for (std::size_t i = 1; i + 1 < side.size(); ++i) {
      steepest = std::max(steepest, std::abs(side[i + 1] - side[i]));
      bend += std::abs(side[i + 1] - 2 * side[i] + side[i - 1]);
    }
    const double range = *std::max_element(side.begin(), side.end()) -
                         *std::min_element(side.begin(), side.end()) + 0.02;
    out.push_back(static_cast<float>(steepest / range));
    out.push_back(static_cast<float>(bend / range / std::max<std::size_t>(side.size(), 1)));
    // How well two flat faces explain the side profile (a box or prism) against a smooth
    // curve (a cylinder, cone or sphere): residual of the best two-step fit, relative.
    {
      const std::size_t n = side.size();
      double best = 1e18, total = 0, mean = 0;
      for (double v : side) mean += v;
      mean /= std::max<std::size_t>(n, 1);
      for (double v : side) total += (v - mean) * (v - mean);
      for (std::size_t cut = 1; cut < n; ++cut) {
        double a = 0, b = 0;
        for (std::size_t i = 0; i < cut; ++i) a += side[i];
        for (std::size_t i = cut; i < n; ++i) b += side[i];
        a /= static_cast<double>(cut);
        b /= static_cast<double>(n - cut);
        double r = 0;
        for (std::size_t i = 0; i < n; ++i)
          r += (side[i] - (i < cut ? a : b)) * (side[i] - (i < cut ? a : b));
        best = std::min(best, r);
      }
      out.push_back(static_cast<float>(n > 1 ? best / (total + 1e-4) : 0.0));
    }
    // The top and bottom outlines across the region: the topmost and bottommost region row
    // of each column, relative to the region's height (a cylinder's top is an elliptic arc,
    // a box's or a prism's straight edges meeting at corners).
    for (int k = 0; k < kContourSamples; ++k) {
      const int x =
          x0 +
          static_cast<int>(std::lround(static_cast<double>(k) * (x1 - x0) / (kContourSamples - 1)));
      int top = -1, bottom = -1;
      for (int y = e.top; y <= e.bottom; ++y)
        if (f.mask[static_cast<std::size_t>(y * p.width + x)]) {
          if (top < 0) top = y;
          bottom = y;
        }
      const double h = std::max(1, e.bottom - e.top);
      out.push_back(top < 0 ? 0.5f : static_cast<float>((top - e.top) / h));
      out.push_back(bottom < 0 ? 0.5f : static_cast<float>((e.bottom - bottom) / h));
    }
    // A lit top: grey level of the highest tenth of rows against the middle rows.
    {
      double upper = 0, middle = 0;
      int nu = 0, nm = 0;
      const int band = std::max(1, (e.bottom - e.top + 1) / 10);
      for (int y = e.top; y <= e.bottom; ++y)
        for (int x = x0; x <= x1; ++x) {
          if (!f.mask[static_cast<std::size_t>(y * p.width + x)]) continue;
          if (y < e.top + band) {
            upper += p.at(x, y);
            ++nu;
          } else if (y >= r0 && y < r1) {
            middle += p.at(x, y);
            ++nm;
          }
        }
      out.push_back(
          static_cast<float>((nu ? upper / nu : 0.0) / ((nm ? middle / nm : 0.0) + 0.05)));
    }
    detail::faceCues(f, x0, x1, e.top, e.bottom, out);
  }

 private:
  ExtractorManifest manifest_;
};

class Patch : public FeatureExtractor {
 public:
  Patch() {
    manifest_.name = "patch";
    manifest_.description =
        "the foveal patch at 12 x 8 and the region's physical size: a raw-pixel baseline";
    manifest_.parameters = {{"columns", "8"}, {"rows", "12"}};
    manifest_.outputSize = 96 + 2;
  }
  const ExtractorManifest& manifest() const override { return manifest_; }
  void extract(const Region& region, const Foveal& f, std::vector<float>& out) const override {
    (void)region;
    out.clear();
    const RetinaImage& p = f.patch;
    cv::Mat img(p.height, p.width, CV_32F, const_cast<float*>(p.intensity.data())), small;
    cv::resize(img, small, cv::Size(8, 12), 0, 0, cv::INTER_AREA);
    for (int y = 0; y < small.rows; ++y)
      for (int x = 0; x < small.cols; ++x) out.push_back(small.at<float>(y, x));
    const Extent e = extent(f);
    out.push_back(
        static_cast<float>(e.top < 0 ? 0.0 : std::log((e.bottom - e.top + 1) * f.metresPerRow)));
    out.push_back(static_cast<float>(
        e.top < 0 ? 0.0 : std::log(std::max(e.maxWidth, 1) * f.metresPerColumn)));
  }

 private:
  ExtractorManifest manifest_;
};

using Factory = std::function<std::unique_ptr<FeatureExtractor>()>;

const std::map<std::string, Factory>& registry() {
  static const std::map<std::string, Factory> factories = {
      {"shape_profile", [] { return std::make_unique<ShapeProfile>(); }},
      {"patch", [] { return std::make_unique<Patch>(); }},
      {"strip_profile", [] { return detail::makeStripProfile(); }},
  };
  return factories;
}

}  // namespace

std::unique_ptr<FeatureExtractor> makeExtractor(const std::string& name) {
  const auto it = registry().find(name);
  return it == registry().end() ? nullptr : it->second();
}

namespace detail {

const FeatureExtractor* sharedExtractor(const std::string& name) {
  // One of each, made on first use (extract() is const and thread-safe): a look need not
  // build an extractor and its manifest strings every time.
  static const std::map<std::string, std::unique_ptr<FeatureExtractor>> shared = [] {
    std::map<std::string, std::unique_ptr<FeatureExtractor>> out;
    for (const auto& [n, make] : registry()) out.emplace(n, make());
    return out;
  }();
  const auto it = shared.find(name);
  return it == shared.end() ? nullptr : it->second.get();
}

}  // namespace detail

std::vector<ExtractorManifest> extractorManifests() {
  std::vector<ExtractorManifest> out;
  for (const auto& [name, make] : registry()) out.push_back(make()->manifest());
  return out;
}

}  // namespace somod::runtime
