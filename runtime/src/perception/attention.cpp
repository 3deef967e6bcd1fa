// One look: both overview retinas, disparity, candidate regions, the region in focus.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <numeric>
#include <sstream>

#include "foveal.h"
#include "grey_smoothing.h"
#include "somod/runtime/features.h"
#include "somod/runtime/perception.h"
#include "unit_directions.h"

namespace somod::runtime {

namespace {

constexpr int kWindow = 7;          // pixels of the block matcher
constexpr int kMinRegion = 2;       // pixels: narrower runs are noise
constexpr int kMinArea = 5;         // pixels of a region in a 2D image
constexpr int kMinStripPixels = 3;  // pixels of a region classified from the strip itself
constexpr int kDepthSide = 4;       // pixels on each side of a depth step
constexpr double kUniqueGap = 3.0;  // pixels of disparity between two matches that conflict
// Insets (1D): pixels whose grey level differs by more than kInsetContrast from the median of
// the face kInsetNear to kInsetFar pixels on either side, at most kInsetWidest of them in a
// row, with at least kInsetNear plain pixels of the region on both sides.
constexpr double kInsetContrast = 0.09;  // grey level, 4.5 noise deviations of the agents
constexpr int kInsetNear = 4, kInsetFar = 10, kInsetWidest = 6;
constexpr int kInsetShare = 4;  // a region holding an inset is one at most 1/4 of its run

// Median of the valid depths in columns [from, to) of the row starting at rowStart; NaN
// when fewer than three are valid.
// At most kDepthSide columns: the values sit on the stack (this runs for every object pixel).
double sideMedian(const std::vector<float>& depth, int rowStart, int from, int to) {
  std::array<float, kDepthSide> v{};
  std::size_t n = 0;
  for (int x = from; x < to && n < v.size(); ++x) {
    const float d = depth[static_cast<std::size_t>(rowStart + x)];
    if (!std::isnan(d)) v[n++] = d;
  }
  if (n < 3) return std::numeric_limits<double>::quiet_NaN();
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n / 2),
                   v.begin() + static_cast<std::ptrdiff_t>(n));
  return v[n / 2];
}

// Smoothed grey levels (a [1 2 1]/4 kernel along rows), into `out`.
void smoothRows(const RetinaImage& img, std::vector<float>& out) {
  out.resize(img.intensity.size());
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      out[static_cast<std::size_t>(y * img.width + x)] = detail::smoothedGrey(img, x, y);
}

struct Geometry {
  Geometry(const RetinaSpec& retina, const Iso3& leftEye, const Iso3& rightEye, double far)
      : spec(retina),
        left(leftEye),
        right(rightEye),
        range(far),
        focal(retina.focal()),
        verticalFocal(retina.verticalFocal()) {}
  const RetinaSpec& spec;
  Iso3 left, right;
  double range;                 // metres: how far the eyes see
  double focal, verticalFocal;  // pixels, worked out once (each is a tangent)
  // pixelDirection() with the focal lengths above: the same arithmetic, the same directions.
  Vec3 direction(double x, double y) const {
    return Vec3(1.0, (0.5 * spec.width - x) / focal, (0.5 * spec.height - y) / verticalFocal)
        .normalized();
  }
  // Triangulates the left pixel (x, y) with disparity d.
  Vec3 point(double x, double y, double d) const {
    const Vec3 a = left.linear() * direction(x, y);
    const Vec3 b = right.linear() * direction(x - d, y);
    return triangulate(left.translation(), a, right.translation(), b);
  }
  // Whether the rays of the left pixel (x, y) and its match at disparity d meet in front of
  // both eyes and within range: a shift whose rays diverge meets them behind the eyes (a
  // point above and behind the head when they look down), which no object can be.
  bool ahead(double x, double y, double d) const {
    return ahead(left.linear() * direction(x, y), x, y, d);
  }
  // The same with the left ray's direction `a` (left.linear() * direction(x, y)) worked out
  // once for every shift tried.
  bool ahead(const Vec3& a, double x, double y, double d) const {
    return meets(a, a.norm(), direction(x - d, y));
  }
  // The same with |a| worked out once and the right pixel's eye-frame direction given.
  bool meets(const Vec3& a, double length, const Vec3& rightPixel) const {
    const Vec3 b = right.linear() * rightPixel;
    double sa = 0, sb = 0;
    return nearestParameters(left.translation(), a, right.translation(), b, sa, sb) && sa > 0 &&
           sb > 0 && sa * length <= range;
  }
  // direction(x - (k - shifts), y) for k in [0, 2 shifts]: the right pixels of every shift
  // tried, made a row at a time (unitDirections: the same values bit for bit).
  void shiftDirections(double x, double y, int shifts, std::vector<double>& across,
                       std::vector<double>& norms, std::vector<Vec3>& out) const {
    const int n = 2 * shifts + 1;
    across.resize(static_cast<std::size_t>(n));
    norms.resize(static_cast<std::size_t>(n));
    out.resize(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k)
      across[static_cast<std::size_t>(k)] =
          (0.5 * spec.width - (x - static_cast<double>(k - shifts))) / focal;
    detail::unitDirections(across.data(), n, (0.5 * spec.height - y) / verticalFocal, norms.data(),
                           out.data());
  }
  double depth(double x, double y, double d) const {
    return (point(x, y, d) - left.translation()).norm();
  }
};

// Splits each row into runs of object pixels, cut at grey-level edges and depth jumps, then
// joins overlapping runs of neighbouring rows (2D) into regions.
// The disparity of a whole region: sum of absolute differences over its bounding box widened
// by kMargin pixels, for every shift, the best refined by a parabola. Thin, plain regions
// (a chair's four legs) match several shifts about as well, each within the noise: when
// other local minima cost less than kTie times the best, the candidates are scored again
// over a window widened by kContext pixels, whose neighbouring shapes (the other legs, in the
// same order in both eyes) tell them apart, and the best of those is taken if it is clearly
// best (under 0.85 of every other). When the wider window leans to another candidate than
// the narrow one without being clear, 0 (the vergence distance). Otherwise the narrow
// window's best is taken if it is clearly best; else 0. Only shifts whose rays meet in front
// of both eyes and within range are matches (Geometry::ahead). NaN when the region cannot be
// matched.
constexpr int kMargin = 4, kContext = 16;  // pixels
constexpr double kTie = 3.0;
// The directions of a region's shifts, kept from one region to the next on each thread.
struct ShiftScratch {
  std::vector<double> across, norms;
  std::vector<Vec3> rightPixels;
};
[[gnu::noinline]] ShiftScratch& shiftScratch() {
  thread_local ShiftScratch scratch;
  return scratch;
}
double regionDisparity(const RetinaImage& left, const RetinaImage& right, const Region& r,
                       int maxShift, const Geometry& g) {
  const double xc = 0.5 * (r.x0 + r.x1), yc = 0.5 * (r.y0 + r.y1);
  const auto sad = [&](int margin, int s) {  // over the region widened by margin columns
    return detail::meanAbsoluteDifference(left, right, std::max(0, r.x0 - margin),
                                          std::min(left.width, r.x1 + margin), r.y0, r.y1, s);
  };
  std::vector<double> cost(static_cast<std::size_t>(2 * maxShift + 1));
  int best = -1;
  const Vec3 centre = g.left.linear() * g.direction(xc, yc);
  const double length = centre.norm();
  ShiftScratch& shifts = shiftScratch();
  std::vector<Vec3>& rightPixels = shifts.rightPixels;
  g.shiftDirections(xc, yc, maxShift, shifts.across, shifts.norms, rightPixels);
  for (int k = 0; k <= 2 * maxShift; ++k) {
    // Shifts that put the region behind the eyes or out of range are not matches.
    cost[static_cast<std::size_t>(k)] =
        g.meets(centre, length, rightPixels[static_cast<std::size_t>(k)])
            ? sad(kMargin, k - maxShift)
            : std::numeric_limits<double>::infinity();
    if (std::isfinite(cost[static_cast<std::size_t>(k)]) &&
        (best < 0 || cost[static_cast<std::size_t>(k)] < cost[static_cast<std::size_t>(best)]))
      best = k;
  }
  if (best < 0) return std::numeric_limits<double>::quiet_NaN();
  const auto at = [&](int k) { return cost[static_cast<std::size_t>(k)]; };
  // Other local minima about as good as the best, scored again over the wider window.
  int pick = best;
  bool tied = false;
  double chosen = 0.0, rival = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= 2 * maxShift; ++k) {
    if (std::abs(k - best) < 3 || !(at(k) < kTie * at(best)) || (k > 0 && at(k) > at(k - 1)) ||
        (k < 2 * maxShift && at(k) > at(k + 1)))
      continue;
    if (!tied) chosen = sad(kContext, best - maxShift);
    tied = true;
    const double c = sad(kContext, k - maxShift);
    if (c < chosen) {
      rival = chosen;
      chosen = c;
      pick = k;
    } else {
      rival = std::min(rival, c);
    }
  }
  // The vergence's disparity, 0, is a match by the same rule as any shift: with the eyes
  // (nearly) parallel its rays meet far beyond the range or never, and the region is unmatched.
  const double vergence =
      std::isfinite(at(maxShift)) ? 0.0 : std::numeric_limits<double>::quiet_NaN();
  if (tied && chosen < 0.85 * rival) {
    best = pick;
  } else {
    // Not unique: trust the vergence, which puts the fixated point at disparity zero. So
    // when the wider window leans to another candidate than the narrow one, though not
    // clearly (alike legs side by side: neither window can say which is which), and when
    // the narrow window's best is not clearly best (a small, faint region).
    if (tied && pick != best) return vergence;
    double narrowRival = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 2 * maxShift; ++k)
      if (std::abs(k - best) >= 3) narrowRival = std::min(narrowRival, at(k));
    if (!(at(best) < 0.85 * narrowRival)) return vergence;
  }
  double d = best - maxShift;
  if (best > 0 && best < 2 * maxShift)
    d += detail::parabolaOffset(at(best - 1), at(best), at(best + 1));
  return d;
}

// The insets of one region of a strip: column ranges [a, b) that stand out from the face
// around them (a door's handle on its leaf is as bright as the leaf on average, but one side
// of a round bar catches the light and the other is in shade). Runs of nearby outstanding
// pixels (gaps of one) are one inset.
std::vector<std::pair<int, int>> insets(const RetinaImage& img, const Region& r) {
  std::vector<std::pair<int, int>> out;
  if (img.height != 1 || r.x1 - r.x0 < 2 * kInsetNear + 6) return out;
  std::array<float, 2 * (kInsetFar - kInsetNear)> face{};
  int a = -1, last = -1;
  const auto close = [&] {
    if (a >= 0 && last + 1 - a <= kInsetWidest && a - r.x0 >= kInsetNear &&
        r.x1 - (last + 1) >= kInsetNear)
      out.emplace_back(a, last + 1);
    a = -1;
  };
  for (int x = r.x0 + kInsetNear; x < r.x1 - kInsetNear; ++x) {
    std::size_t n = 0;
    for (int d = kInsetNear; d < kInsetFar; ++d)
      for (int side : {x - d, x + d})
        if (side >= r.x0 && side < r.x1) face[n++] = img.at(side);
    if (n < 6) continue;
    std::nth_element(face.begin(), face.begin() + static_cast<std::ptrdiff_t>(n / 2),
                     face.begin() + static_cast<std::ptrdiff_t>(n));
    if (std::abs(img.at(x) - face[n / 2]) <= kInsetContrast) continue;
    if (a >= 0 && x > last + 2) close();
    if (a < 0) a = x;
    last = x;
  }
  close();
  return out;
}

std::vector<Region> segment(const RetinaImage& img, const RetinaImage& right,
                            const std::vector<float>& smooth, const std::vector<float>& disparity,
                            const Geometry& g, const PipelineSettings& s) {
  struct Run {
    int y, x0, x1, label;
  };
  std::vector<Run> runs;
  std::vector<float> depth(smooth.size(), std::numeric_limits<float>::quiet_NaN());
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const float d = disparity[static_cast<std::size_t>(y * img.width + x)];
      if (!std::isnan(d))
        depth[static_cast<std::size_t>(y * img.width + x)] =
            static_cast<float>(g.depth(x + 0.5, y + 0.5, d));
    }
  for (int y = 0; y < img.height; ++y) {
    int start = -1;
    for (int x = 0; x <= img.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y * img.width + x);
      const bool object = x < img.width && smooth[i] > s.threshold;
      bool cut = false;
      if (object && start >= 0) {
        cut = std::abs(smooth[i] - smooth[i - 1]) > s.edge;
        if (!cut) {
          // A step in depth between the medians of a few pixels on either side: single
          // pixels' disparities are too noisy to split on.
          const double before =
              sideMedian(depth, y * img.width, std::max(start, x - kDepthSide), x);
          const double after =
              sideMedian(depth, y * img.width, x, std::min(img.width, x + kDepthSide));
          cut = !std::isnan(before) && !std::isnan(after) && std::abs(after - before) > s.depthStep;
        }
      }
      if ((!object || cut) && start >= 0) {
        if (x - start >= kMinRegion) runs.push_back({y, start, x, -1});
        start = -1;
      }
      if (object && start < 0) start = x;
    }
  }
  // Union of runs that overlap in neighbouring rows.
  std::vector<int> parent(runs.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int i) {
    return parent[static_cast<std::size_t>(i)] == i
               ? i
               : parent[static_cast<std::size_t>(i)] = find(parent[static_cast<std::size_t>(i)]);
  };
  for (std::size_t a = 0; a < runs.size(); ++a)
    for (std::size_t b = a + 1; b < runs.size() && runs[b].y <= runs[a].y + 1; ++b)
      if (runs[b].y == runs[a].y + 1 && runs[b].x0 < runs[a].x1 && runs[a].x0 < runs[b].x1)
        parent[static_cast<std::size_t>(find(static_cast<int>(b)))] = find(static_cast<int>(a));
  std::vector<Region> regions;
  std::vector<int> area;  // pixels of each region
  std::vector<int> regionOf(runs.size(), -1);
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const int root = find(static_cast<int>(r));
    if (regionOf[static_cast<std::size_t>(root)] < 0) {
      regionOf[static_cast<std::size_t>(root)] = static_cast<int>(regions.size());
      Region reg;
      reg.x0 = runs[r].x0;
      reg.x1 = runs[r].x1;
      reg.y0 = runs[r].y;
      reg.y1 = runs[r].y + 1;
      regions.push_back(reg);
      area.push_back(0);
    }
    area[static_cast<std::size_t>(regionOf[static_cast<std::size_t>(root)])] +=
        runs[r].x1 - runs[r].x0;
    Region& reg = regions[static_cast<std::size_t>(regionOf[static_cast<std::size_t>(root)])];
    reg.x0 = std::min(reg.x0, runs[r].x0);
    reg.x1 = std::max(reg.x1, runs[r].x1);
    reg.y0 = std::min(reg.y0, runs[r].y);
    reg.y1 = std::max(reg.y1, runs[r].y + 1);
  }
  // Depth and position of each region: match its whole extent, outline included (the
  // outline against the background is what flat, untextured faces give to match).
  std::vector<Region> matched;
  for (std::size_t k = 0; k < regions.size(); ++k) {
    Region& reg = regions[k];
    // In images, specks of noise on a dark surface: a region needs a few pixels.
    if (img.height > 1 && area[k] < kMinArea) continue;
    reg.disparity = regionDisparity(img, right, reg, std::max(4, img.width / 4), g);
    if (!std::isnan(reg.disparity)) matched.push_back(reg);
  }
  // Each place of the right retina shows one thing: when two regions' matches land on the
  // same columns there (a leg's window on another leg's, among four alike legs), the one
  // farther from the vergence is the mismatch and gets the vergence's disparity, 0, when that
  // is a match (else none: NaN, and the region is left out below).
  for (Region& a : matched)
    for (const Region& b : matched) {
      if (&a == &b || a.y1 <= b.y0 || b.y1 <= a.y0 ||
          std::abs(a.disparity) <= std::abs(b.disparity) + kUniqueGap)
        continue;
      const double overlap = std::min(a.x1 - a.disparity, b.x1 - b.disparity) -
                             std::max(a.x0 - a.disparity, b.x0 - b.disparity);
      if (overlap >= 0.5 * std::min(a.x1 - a.x0, b.x1 - b.x0))
        a.disparity = g.ahead(0.5 * (a.x0 + a.x1), 0.5 * (a.y0 + a.y1), 0.0)
                          ? 0.0
                          : std::numeric_limits<double>::quiet_NaN();
    }
  std::vector<Region> out;
  for (Region& reg : matched) {
    const int cy = (reg.y0 + reg.y1) / 2;
    const double d = reg.disparity;
    const double xc = 0.5 * (reg.x0 + reg.x1), yc = 0.5 * (reg.y0 + reg.y1);
    reg.position = g.point(xc, yc, d);
    reg.depth = (reg.position - g.left.translation()).norm();
    reg.error = 0.5 * (g.point(xc, yc, d + 0.5) - g.point(xc, yc, d - 0.5)).norm();
    // Kept only where its rays meet, ahead and within the range, at the refined disparity
    // too (the same rule as the shifts tried; NaN, no match, meets nowhere).
    if (!g.ahead(xc, yc, d)) continue;
    // Beside another object at a similar depth (a handle on a door leaf): sample just outside.
    for (int x : {reg.x0 - 1, reg.x1}) {
      if (x < 0 || x >= img.width) continue;
      const std::size_t i = static_cast<std::size_t>(cy * img.width + x);
      if (smooth[i] > s.threshold && !std::isnan(depth[i]) &&
          std::abs(depth[i] - reg.depth) < 2 * s.depthStep)
        reg.besideObject = true;
    }
    out.push_back(reg);
  }
  // Insets come after the regions, with their own stereo position. They are looked for in
  // each whole run of object pixels, across the cuts between regions (a handle's own edges
  // often cut the leaf's run there).
  std::vector<Region> spans;
  if (img.height == 1)
    for (int x = 0, start = -1; x <= img.width; ++x) {
      const bool object = x < img.width && smooth[static_cast<std::size_t>(x)] > s.threshold;
      if (object && start < 0) start = x;
      if (!object && start >= 0) {
        Region span;
        span.x0 = start;
        span.x1 = x;
        spans.push_back(span);
        start = -1;
      }
    }
  std::vector<std::vector<std::pair<int, int>>> spanInsets;
  for (const Region& span : spans) spanInsets.push_back(insets(img, span));
  // A region with the same run going on on both sides (a handle its own edges cut out of
  // the leaf's run) is an inset too when it is about as narrow as one (its cut edges add a
  // pixel or two on each side), or when it holds one and is a small share of the run (a
  // handle seen from near or at a slant, wider than an inset, its highlight the inset).
  for (Region& reg : out)
    for (std::size_t k = 0; k < spans.size(); ++k) {
      const Region& span = spans[k];
      if (reg.x0 - span.x0 < kInsetNear || span.x1 - reg.x1 < kInsetNear) continue;
      const int width = reg.x1 - reg.x0;
      bool holds = false;
      for (const auto& [a, b] : spanInsets[k]) holds |= a >= reg.x0 && b <= reg.x1;
      if (width <= kInsetWidest + 3 || (holds && kInsetShare * width <= span.x1 - span.x0)) {
        reg.besideObject = true;
        reg.inset = true;
      }
    }
  for (std::size_t k = 0; k < spans.size(); ++k)
    for (const auto& [a, b] : spanInsets[k]) {
      Region in;
      in.x0 = a;
      in.x1 = b;
      const double d = regionDisparity(img, right, in, std::max(4, img.width / 4), g);
      if (std::isnan(d)) continue;
      const double xc = 0.5 * (a + b);
      in.disparity = d;
      in.position = g.point(xc, 0.5, d);
      in.depth = (in.position - g.left.translation()).norm();
      in.error = 0.5 * (g.point(xc, 0.5, d + 0.5) - g.point(xc, 0.5, d - 0.5)).norm();
      if (!g.ahead(xc, 0.5, d)) continue;
      in.besideObject = true;
      in.inset = true;
      out.push_back(in);
    }
  return out;
}

// What is in focus for an extractor that reads the overview (no saccade): the left retina's
// row through the region's middle, the region's columns as the mask, and each of its pixels'
// depth triangulated from the overview's disparity.
Foveal overviewFovea(const Look& l, const Region& r, const Geometry& g) {
  Foveal f;
  f.saccade = false;
  const int w = l.left.width, y = (r.y0 + r.y1) / 2;
  const auto row = static_cast<std::ptrdiff_t>(y) * w;
  f.patch.width = w;
  f.patch.height = 1;
  f.patch.intensity.assign(l.left.intensity.begin() + row, l.left.intensity.begin() + row + w);
  f.mask.assign(static_cast<std::size_t>(w), 0);
  f.pixelDepth.assign(static_cast<std::size_t>(w), std::numeric_limits<float>::quiet_NaN());
  for (int x = std::max(0, r.x0); x < std::min(w, r.x1); ++x) {
    f.mask[static_cast<std::size_t>(x)] = 1;
    const float d = l.disparity[static_cast<std::size_t>(row + x)];
    if (std::isnan(d) || !g.ahead(x + 0.5, y + 0.5, d)) continue;
    const Vec3 p = g.point(x + 0.5, y + 0.5, d);
    const double metres = (p - g.left.translation()).norm();
    if (metres < g.range) f.pixelDepth[static_cast<std::size_t>(x)] = static_cast<float>(metres);
  }
  f.depth = r.depth;
  f.metresPerColumn = r.depth * g.spec.fieldOfView / w;
  f.metresPerRow = g.spec.verticalFieldOfView > 0
                       ? r.depth * g.spec.verticalFieldOfView / std::max(1, l.left.height)
                       : f.metresPerColumn;  // square pixels
  f.inset = r.inset;
  f.eye = g.left;
  return f;
}

}  // namespace

bool PipelineSettings::operator==(const PipelineSettings& o) const {
  return retina.width == o.retina.width && retina.height == o.retina.height &&
         retina.fieldOfView == o.retina.fieldOfView && extractor == o.extractor &&
         threshold == o.threshold && edge == o.edge && depthStep == o.depthStep &&
         fovealColumns == o.fovealColumns && fovealRows == o.fovealRows &&
         scanHalfHeight == o.scanHalfHeight && fovealStereo == o.fovealStereo &&
         widenFovea == o.widenFovea;
}

std::string PipelineSettings::describe() const {
  std::ostringstream s;
  s << (retina.height > 1 ? std::to_string(retina.width) + "x" + std::to_string(retina.height)
                          : "1d " + std::to_string(retina.width))
    << " px, " << retina.fieldOfView << " rad, " << extractor;
  const FeatureExtractor* e = detail::sharedExtractor(extractor);
  if (e != nullptr && !e->manifest().foveal)
    s << ", no saccade";
  else if (fovealStereo)
    s << ", foveal stereo";
  return s.str();
}

int attendNearestCentre(const std::vector<Region>& regions, int width, int height) {
  int best = -1;
  double bestDistance = 1e18;
  for (std::size_t i = 0; i < regions.size(); ++i) {
    if (regions[i].inset) continue;  // whole regions only (training views show whole objects)
    const double dx = 0.5 * (regions[i].x0 + regions[i].x1) - 0.5 * width;
    const double dy = 0.5 * (regions[i].y0 + regions[i].y1) - 0.5 * height;
    if (dx * dx + dy * dy < bestDistance) {
      bestDistance = dx * dx + dy * dy;
      best = static_cast<int>(i);
    }
  }
  return best;
}

bool recognisable(const Foveal& fovea, const PipelineSettings& settings) {
  const auto pixels = std::count(fovea.mask.begin(), fovea.mask.end(), 1);
  return pixels >= (fovea.saccade ? std::max(1, settings.fovealRows / 2) : kMinStripPixels);
}

namespace {
// This thread's buffers for overview(), looked up once a look (out of line: see
// threadScratch() in retina_render.cpp).
struct OverviewScratch {
  std::vector<double> cost;   // the block matcher's costs
  std::vector<float> smooth;  // the smoothed grey levels
};
[[gnu::noinline]] OverviewScratch& overviewScratch() {
  thread_local OverviewScratch scratch;
  return scratch;
}
}  // namespace

Look overview(const RetinaRenderer& renderer, const RetinaRenderer::Scene& scene,
              const EyePoses& eyes, const PipelineSettings& settings, double range, double noise,
              Rng& rng) {
  Look out;
  overview(renderer, scene, eyes, settings, range, noise, rng, out);
  return out;
}

void overview(const RetinaRenderer& renderer, const RetinaRenderer::Scene& scene,
              const EyePoses& eyes, const PipelineSettings& settings, double range, double noise,
              Rng& rng, Look& out) {
  out.focus = -1;
  out.observation.reset();
  const Geometry g(settings.retina, leftEyeFrame(eyes), rightEyeFrame(eyes), range);
  // Every pixel of both retinas is written: the window is the whole retina.
  renderer.render(scene, g.left, settings.retina, range, noise, &rng, out.left);
  renderer.render(scene, g.right, settings.retina, range, noise, &rng, out.right);
  const int w = settings.retina.width;
  out.disparity.resize(out.left.intensity.size());  // every row written by stripDisparity()
  const int maxShift = std::max(4, w / 4);
  OverviewScratch& scratch = overviewScratch();
  std::vector<double>& cost = scratch.cost;
  std::vector<float>& smooth = scratch.smooth;
  for (int y = 0; y < out.left.height; ++y) {
    const std::size_t row = static_cast<std::size_t>(y * w);
    stripDisparity(&out.left.intensity[row], &out.right.intensity[row], w, kWindow, maxShift,
                   settings.threshold, &out.disparity[row], cost);
  }
  smoothRows(out.left, smooth);
  out.regions = segment(out.left, out.right, smooth, out.disparity, g, settings);
}

void attend(Look& look, int focus, const RetinaRenderer& renderer,
            const RetinaRenderer::Scene& scene, const EyePoses& eyes,
            const PipelineSettings& settings, double range, double noise, Rng& rng) {
  look.focus = focus;
  look.observation.reset();
  if (focus < 0 || focus >= static_cast<int>(look.regions.size())) return;
  const Geometry g(settings.retina, leftEyeFrame(eyes), rightEyeFrame(eyes), range);
  const int w = settings.retina.width;
  Observation obs;
  obs.region = look.regions[static_cast<std::size_t>(focus)];
  const FeatureExtractor* extractor = detail::sharedExtractor(settings.extractor);
  obs.fovea = extractor != nullptr && !extractor->manifest().foveal
                  ? overviewFovea(look, obs.region, g)
                  : detail::foveate(renderer, scene, g.left, g.right.translation(), obs.region,
                                    settings, range, noise, rng);
  const std::size_t centre = static_cast<std::size_t>(((obs.region.y0 + obs.region.y1) / 2) * w +
                                                      (obs.region.x0 + obs.region.x1) / 2);
  obs.truthInstance = look.left.instance[centre];
  obs.truthPart = look.left.part[centre];
  if (extractor != nullptr && recognisable(obs.fovea, settings)) {
    const auto start = std::chrono::steady_clock::now();
    extractor->extract(obs.region, obs.fovea, obs.features);
    obs.featureSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  look.observation = std::move(obs);
}

Look look(const RetinaRenderer& renderer, const RetinaRenderer::Scene& scene, const EyePoses& eyes,
          const PipelineSettings& settings, double range, double noise, Rng& rng,
          const AttentionPolicy& policy) {
  Look out = overview(renderer, scene, eyes, settings, range, noise, rng);
  const int focus = policy
                        ? policy(out.regions)
                        : attendNearestCentre(out.regions, settings.retina.width, out.left.height);
  attend(out, focus, renderer, scene, eyes, settings, range, noise, rng);
  return out;
}

}  // namespace somod::runtime
