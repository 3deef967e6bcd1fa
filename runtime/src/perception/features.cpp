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
#include "silhouette_cues.h"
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

using detail::Extent;
using detail::extent;

constexpr int kWidthSamples = 10;
constexpr int kShadeSamples = 8;
constexpr int kCoarseColumns = 6, kCoarseRows = 8;
constexpr int kGrid = 8;
constexpr int kSideSamples = 12;
constexpr int kContourSamples = 12;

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
    // The silhouette's groups, then 9 derivative responses, the patch's mean and spread, the
    // coarse view, the grid and the face cues.
    manifest_.outputSize =
        detail::silhouetteCueCount(kWidthSamples, kShadeSamples, kSideSamples, kContourSamples) +
        9 + 2 + kCoarseColumns * kCoarseRows + kGrid * kGrid + detail::faceCueCount();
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
    detail::sizeCues(f, e, out);
    detail::widthProfile(e, kWidthSamples, out);
    detail::shadeProfiles(f, e, kShadeSamples, out);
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
    const int x0 = e.x0, x1 = e.x1;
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
    detail::sideCues(f, e, kSideSamples, out);
    detail::contourCues(f, e, kContourSamples, out);
    detail::litTopCue(f, e, out);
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
      {"glimpse_profile", [] { return detail::makeGlimpseProfile(); }},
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
