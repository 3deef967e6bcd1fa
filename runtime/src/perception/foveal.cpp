#include "foveal.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace somod::runtime::detail {

Iso3 lookingAlong(const Vec3& origin, const Vec3& direction) {
  Iso3 f = Iso3::Identity();
  const Vec3 x = direction.normalized();
  Vec3 y = Vec3::UnitZ().cross(x);
  if (y.norm() < 1e-9) y = Vec3::UnitY();
  y.normalize();
  f.linear().col(0) = x;
  f.linear().col(1) = y;
  f.linear().col(2) = x.cross(y);
  f.translation() = origin;
  return f;
}

namespace {

constexpr int kCoarseRows = 12;
constexpr double kWidthMargin = 1.8;  // the fovea spans this many times the region's width
constexpr double kFineMargin = 0.75;  // coarse rows or columns of the fine scan beyond the region
constexpr int kFineWidenings = 3;     // at most, of the fine view, each by kFineWidening
constexpr double kFineWidening = 1.5;

// An object pixel: above the threshold, and so is the mean of its 3 x 3 neighbourhood, or of
// the three pixels in line with it across or down (a lone noise pixel above the threshold
// is not the object, a leg one pixel wide is).
std::vector<unsigned char> objectPixels(const RetinaImage& p, double threshold) {
  std::vector<unsigned char> out(p.intensity.size(), 0);
  const int w = p.width, h = p.height;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (p.at(x, y) <= threshold) continue;
      double sum = 0;
      int n = 0;
      if (x > 0 && y > 0 && x + 1 < w && y + 1 < h) {
        // All nine inside: the same sum, in the same order, without the bounds.
        for (int dy = -1; dy <= 1; ++dy) {
          const float* const row = &p.intensity[static_cast<std::size_t>((y + dy) * w + x)];
          sum += row[-1];
          sum += row[0];
          sum += row[1];
        }
        n = 9;
      } else {
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            if (x + dx >= 0 && y + dy >= 0 && x + dx < w && y + dy < h) {
              sum += p.at(x + dx, y + dy);
              ++n;
            }
      }
      if (sum > threshold * n) {
        out[static_cast<std::size_t>(y * w + x)] = 1;
        continue;
      }
      const bool across =
          x > 0 && x + 1 < w && p.at(x - 1, y) + p.at(x, y) + p.at(x + 1, y) > 3 * threshold;
      const bool down =
          y > 0 && y + 1 < h && p.at(x, y - 1) + p.at(x, y) + p.at(x, y + 1) > 3 * threshold;
      out[static_cast<std::size_t>(y * w + x)] = across || down ? 1 : 0;
    }
  return out;
}

// Where to start the region's component: the pixel of `on` on the middle rows nearest the
// centre column and within an eighth of the width of it (the view is centred on the strip's
// region, and stereo puts the region's centre a column or two off: a thin leg can miss the
// centre column); else the one of the centre column nearest the middle row. -1 when neither.
int nearCentre(const std::vector<unsigned char>& on, int w, int h) {
  const auto at = [&](int x, int y) { return on[static_cast<std::size_t>(y * w + x)] != 0; };
  for (int y : {h / 2, h / 2 - 1})
    if (y >= 0 && y < h)
      for (int d = 0; d <= w / 8; ++d)
        for (int x : {w / 2 - d, w / 2 + d})
          if (x >= 0 && x < w && at(x, y)) return y * w + x;
  for (int d = 0; d <= h; ++d)
    for (int y : {h / 2 - d, h / 2 + d})
      if (y >= 0 && y < h && at(w / 2, y)) return y * w + w / 2;
  return -1;
}

// The component of object pixels holding nearCentre()'s pixel (flood fill, 4-connected): the
// region's silhouette, faces of different shading included.
std::vector<unsigned char> centreComponent(const RetinaImage& p, const PipelineSettings& s) {
  std::vector<unsigned char> mask(p.intensity.size(), 0);
  const std::vector<unsigned char> object = objectPixels(p, s.threshold);
  const int seed = nearCentre(object, p.width, p.height);
  if (seed < 0) return mask;
  std::vector<int> stack{seed};
  mask[static_cast<std::size_t>(seed)] = 1;
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    const int x = i % p.width, y = i / p.width;
    const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
    for (int k = 0; k < 4; ++k) {
      if (nx[k] < 0 || ny[k] < 0 || nx[k] >= p.width || ny[k] >= p.height) continue;
      const int j = ny[k] * p.width + nx[k];
      if (mask[static_cast<std::size_t>(j)] || !object[static_cast<std::size_t>(j)]) continue;
      mask[static_cast<std::size_t>(j)] = 1;
      stack.push_back(j);
    }
  }
  return mask;
}

// The component holding the centre column that stops at grey-level edges: for an inset (a
// handle on a leaf of the same brightness), whose outline is an edge, not the background.
// Edge pixels: a Sobel gradient (per pixel) above kInsetEdge, well above the noise's and a
// round bar's shading, below a silhouette's step; the component takes in the edge pixels
// along its border.
constexpr double kInsetEdge = 0.04;  // grey level per pixel
std::vector<unsigned char> insetComponent(const RetinaImage& p, const PipelineSettings& s) {
  const int w = p.width, h = p.height;
  std::vector<unsigned char> mask(p.intensity.size(), 0);
  const std::vector<unsigned char> object = objectPixels(p, s.threshold);
  std::vector<unsigned char> edge(p.intensity.size(), 0);
  const auto at = [&](int x, int y) {
    return p.at(std::clamp(x, 0, w - 1), std::clamp(y, 0, h - 1));
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double gx = (at(x + 1, y - 1) + 2 * at(x + 1, y) + at(x + 1, y + 1) - at(x - 1, y - 1) -
                         2 * at(x - 1, y) - at(x - 1, y + 1)) /
                        8.0;
      const double gy = (at(x - 1, y + 1) + 2 * at(x, y + 1) + at(x + 1, y + 1) - at(x - 1, y - 1) -
                         2 * at(x, y - 1) - at(x + 1, y - 1)) /
                        8.0;
      edge[static_cast<std::size_t>(y * w + x)] = std::abs(gx) + std::abs(gy) > kInsetEdge;
    }
  const auto open = [&](int i) {
    return object[static_cast<std::size_t>(i)] && !edge[static_cast<std::size_t>(i)];
  };
  int seed = -1;
  for (int d = 0; d <= h && seed < 0; ++d)
    for (int y : {h / 2 - d, h / 2 + d})
      if (y >= 0 && y < h && open(y * w + w / 2)) {
        seed = y * w + w / 2;
        break;
      }
  if (seed < 0) return mask;
  std::vector<int> stack{seed};
  mask[static_cast<std::size_t>(seed)] = 1;
  std::vector<int> border;
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    const int x = i % w, y = i / w;
    const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
    for (int k = 0; k < 4; ++k) {
      if (nx[k] < 0 || ny[k] < 0 || nx[k] >= w || ny[k] >= h) continue;
      const int j = ny[k] * w + nx[k];
      if (mask[static_cast<std::size_t>(j)] || !object[static_cast<std::size_t>(j)]) continue;
      if (edge[static_cast<std::size_t>(j)]) {
        border.push_back(j);
        continue;
      }
      mask[static_cast<std::size_t>(j)] = 1;
      stack.push_back(j);
    }
  }
  for (int j : border) mask[static_cast<std::size_t>(j)] = 1;
  return mask;
}

bool touchesSides(const std::vector<unsigned char>& mask, int w, int h) {
  for (int y = 0; y < h; ++y)
    if (mask[static_cast<std::size_t>(y * w)] || mask[static_cast<std::size_t>(y * w + w - 1)])
      return true;
  return false;
}

// The piece the strip looked at in the coarse mask: the run, along its row, through the
// pixel nearCentre() picks. False when the mask is empty.
struct Piece {
  int row = -1, x0 = 0, x1 = -1;
  int width() const { return x1 - x0 + 1; }
};
bool findPiece(const std::vector<unsigned char>& mask, int w, int h, Piece& piece) {
  const int seed = nearCentre(mask, w, h);
  if (seed < 0) return false;
  const auto on = [&](int x, int y) { return mask[static_cast<std::size_t>(y * w + x)] != 0; };
  piece.row = seed / w;
  piece.x0 = piece.x1 = seed % w;
  while (piece.x0 > 0 && on(piece.x0 - 1, piece.row)) --piece.x0;
  while (piece.x1 + 1 < w && on(piece.x1 + 1, piece.row)) ++piece.x1;
  return true;
}

// Whether the strip's piece of the mask is narrow under a shape at least kPieceRatio times
// wider above it (a chair's leg under its seat).
constexpr double kPieceRatio = 2.0;
bool narrowPieceOfLarger(const std::vector<unsigned char>& mask, int w, const Piece& piece) {
  if (piece.row <= 0) return false;
  int above = 0;
  for (int y = 0; y < piece.row; ++y) {
    int n = 0;
    for (int x = 0; x < w; ++x) n += mask[static_cast<std::size_t>(y * w + x)];
    above = std::max(above, n);
  }
  return above >= kPieceRatio * piece.width() + 2;
}

// The coarse rows of a strip's scan lie a tenth of a metre apart at 3 m: a chair's seat,
// thin and seen nearly edge-on, can fall between the row of a leg's top and the row above,
// so that the leg looks like a whole object. When the piece's top is inside the view, this
// scans kProbeRows rows between the two; a shape there, over the piece's columns, joined to
// it row by row and at least kPieceRatio times wider, makes the piece a part of it. Only the
// flag changes: what is classified is the same foveal view. Like the coarse mask, the probe
// joins by the image alone, not by depth (it once also asked the renderer's depth of each
// pixel, which the eyes do not see; no look of the measures or tests changed without it).
constexpr int kProbeRows = 6;
bool wideShapeAbove(const RetinaRenderer& renderer, const RetinaRenderer::Scene& scene,
                    const Iso3& eye, const RetinaSpec& coarse, const RetinaImage& first,
                    const std::vector<unsigned char>& mask, const Piece& piece, double range,
                    double noise, Rng& rng, const PipelineSettings& settings) {
  const int w = first.width, h = first.height;
  const int row = piece.row, x0 = piece.x0, x1 = piece.x1, strip = piece.width();
  if (kPieceRatio * strip + 2 > w) return false;  // nothing in view could be that much wider
  int top = row;
  for (int y = row - 1; y >= 0; --y) {
    bool any = false;
    for (int x = x0; x <= x1; ++x) any |= mask[static_cast<std::size_t>(y * w + x)] != 0;
    if (!any) break;
    top = y;
  }
  if (top == 0) return false;  // the piece runs off the view: the widening saw what is above
  // Pixel centres of the probe from the centre of row `top` to that of row `top - 1`.
  const double fv = coarse.verticalFocal();
  const double lower = std::atan((0.5 * h - (top + 0.5)) / fv),
               upper = std::atan((0.5 * h - (top - 0.5)) / fv);
  RetinaSpec probe = coarse;
  probe.height = kProbeRows;
  probe.verticalFieldOfView = (upper - lower) * kProbeRows / (kProbeRows - 1);
  const Iso3 probeEye = lookingAlong(
      eye.translation(), eye.linear() * Vec3(1.0, 0.0, std::tan(0.5 * (lower + upper))));
  RetinaImage seen;
  renderer.render(scene, probeEye, probe, range, noise, &rng, seen);
  const std::vector<unsigned char> object = objectPixels(seen, settings.threshold);
  int lo = x0, hi = x1;                        // the columns joined to the piece so far
  for (int y = kProbeRows - 1; y >= 0; --y) {  // from the piece's top upwards
    const auto inShape = [&](int x) { return object[static_cast<std::size_t>(y * w + x)] != 0; };
    int best0 = -1, best1 = -2;
    for (int x = 0; x < w;) {
      if (!inShape(x)) {
        ++x;
        continue;
      }
      int e = x;
      while (e + 1 < w && inShape(e + 1)) ++e;
      if (e >= lo && x <= hi && e - x > best1 - best0) {
        best0 = x;
        best1 = e;
      }
      x = e + 1;
    }
    if (best0 < 0) return false;  // the piece ends here, under nothing
    if (best1 - best0 + 1 >= kPieceRatio * strip + 2) return true;
    lo = best0;
    hi = best1;
  }
  return false;
}
}  // namespace

Foveal foveate(const RetinaRenderer& renderer, const RetinaRenderer::Scene& scene,
               const Iso3& leftEye, const Vec3& rightEye, const Region& region,
               const PipelineSettings& settings, double range, double noise, Rng& rng) {
  Foveal f;
  const RetinaSpec& overview = settings.retina;
  double depth = std::max(region.depth, 0.05);
  // The saccade: the left eye's line of sight onto the region's centre.
  const Vec3 toCentre = region.position - leftEye.translation();
  const double angularWidth = (region.x1 - region.x0) / overview.focal();
  RetinaSpec coarse;
  coarse.width = settings.fovealColumns;
  coarse.fieldOfView = std::clamp(kWidthMargin * angularWidth, 0.01, 1.5);
  if (overview.height > 1) {
    // A 2D retina already saw the outline: frame it with a margin.
    const double angularHeight = (region.y1 - region.y0) / overview.verticalFocal();
    coarse.height = settings.fovealRows;
    coarse.verticalFieldOfView = std::clamp(1.3 * angularHeight, 0.01, 1.5);
  } else {
    coarse.height = kCoarseRows;
    coarse.verticalFieldOfView = 2.0 * std::atan(settings.scanHalfHeight / depth);
  }
  Iso3 eye = lookingAlong(leftEye.translation(), toCentre);
  RetinaImage first;
  std::vector<unsigned char> mask;
  // Widen the view while the region runs off its sides, and heighten it while it runs off
  // its top or bottom (the overview may have seen only part of a large object).
  constexpr double kWidest = 1.4;  // radians
  // An inset's outline is its grey-level edge; when the edges do not close it off from
  // the face around it, it is looked at as any region.
  bool inset = region.inset;
  for (int widen = 0; widen < 4; ++widen) {
    renderer.render(scene, eye, coarse, range, noise, &rng, first);
    if (inset) {
      mask = insetComponent(first, settings);
      if (!touchesSides(mask, first.width, first.height)) break;
      inset = false;
    }
    mask = centreComponent(first, settings);
    bool sides = false, ends = false;
    for (int y = 0; y < first.height; ++y)
      sides |= mask[static_cast<std::size_t>(y * first.width)] ||
               mask[static_cast<std::size_t>(y * first.width + first.width - 1)];
    for (int x = 0; x < first.width; ++x)
      ends |= mask[static_cast<std::size_t>(x)] ||
              mask[static_cast<std::size_t>((first.height - 1) * first.width + x)];
    const bool wider = sides && coarse.fieldOfView < kWidest;
    const bool taller = ends && coarse.verticalFieldOfView < kWidest && overview.height == 1;
    if (!wider && !taller) break;
    if (wider) coarse.fieldOfView = std::min(2.0 * coarse.fieldOfView, kWidest);
    if (taller) coarse.verticalFieldOfView = std::min(2.0 * coarse.verticalFieldOfView, kWidest);
  }
  // The strip's piece of the coarse mask (1D retinas): narrow under a wider shape, it is a
  // part of that shape.
  Piece piece;
  const bool hasPiece = overview.height == 1 && findPiece(mask, first.width, first.height, piece);
  f.pieceOfLarger = hasPiece && narrowPieceOfLarger(mask, first.width, piece);
  int top = first.height, bottom = -1;
  for (int y = 0; y < first.height; ++y)
    for (int x = 0; x < first.width; ++x)
      if (mask[static_cast<std::size_t>(y * first.width + x)]) {
        top = std::min(top, y);
        bottom = std::max(bottom, y);
      }
  if (bottom < 0) {
    f.patch = std::move(first);
    f.mask = std::move(mask);
    f.eye = eye;
    f.depth = depth;
    f.metresPerColumn = depth * coarse.fieldOfView / coarse.width;
    f.metresPerRow = depth * coarse.verticalFieldOfView / coarse.height;
    return f;
  }
  f.clippedTop = top == 0;
  f.clippedBottom = bottom == first.height - 1;
  for (int x = 0; x < first.width && top > 0; ++x)
    if (mask[static_cast<std::size_t>(top * first.width + x)] &&
        first.at(x, top - 1) > settings.threshold)
      f.attachedAbove = true;
  if (overview.height > 1) {
    f.patch = std::move(first);
    f.mask = std::move(mask);
    f.eye = eye;
  } else {
    // Fine scan from the middle of the coarse row above the top to that of the row below the
    // bottom (the outline lies in between), and across the columns the region spans with a
    // margin of kFineMargin columns: the region fills most of the fine view.
    int left = first.width, right = -1;
    for (int y = top; y <= bottom; ++y)
      for (int x = 0; x < first.width; ++x)
        if (mask[static_cast<std::size_t>(y * first.width + x)]) {
          left = std::min(left, x);
          right = std::max(right, x);
        }
    const double rowAngle = coarse.verticalFieldOfView / coarse.height;
    const double upper =
        0.5 * coarse.verticalFieldOfView - std::max(top - kFineMargin, 0.0) * rowAngle;
    const double lower =
        0.5 * coarse.verticalFieldOfView -
        std::min(bottom + 1 + kFineMargin, static_cast<double>(first.height)) * rowAngle;
    const double f0 = coarse.focal();
    const double leftTan = (0.5 * coarse.width - std::max(left - kFineMargin, 0.0)) / f0;
    const double rightTan =
        (0.5 * coarse.width - std::min(right + 1 + kFineMargin, 1.0 * coarse.width)) / f0;
    const Vec3 mid =
        eye.linear() * Vec3(1.0, 0.5 * (leftTan + rightTan), std::tan(0.5 * (upper + lower)));
    const Iso3 coarseEye = eye;
    eye = lookingAlong(leftEye.translation(), mid);
    RetinaSpec fine = coarse;
    fine.fieldOfView = std::max(2.0 * std::atan(0.5 * (leftTan - rightTan)), 0.005);
    fine.height = settings.fovealRows;
    fine.verticalFieldOfView = std::max(upper - lower, 0.005);
    renderer.render(scene, eye, fine, range, noise, &rng, f.patch);
    f.mask = inset ? insetComponent(f.patch, settings) : centreComponent(f.patch, settings);
    // The coarse rows can miss the object's widest part (a cone's base seen level falls
    // between two of them): widen the view about its centre while the silhouette runs off
    // its sides.
    for (int widen = 0; settings.widenFovea && !inset && widen < kFineWidenings &&
                        fine.fieldOfView < kWidest && touchesSides(f.mask, fine.width, fine.height);
         ++widen) {
      fine.fieldOfView = std::min(kFineWidening * fine.fieldOfView, kWidest);
      renderer.render(scene, eye, fine, range, noise, &rng, f.patch);
      f.mask = centreComponent(f.patch, settings);
    }
    f.inset = inset;
    f.eye = eye;
    // After the fine scan, so that the fovea's noise is the same with or without the probe.
    if (hasPiece && !f.pieceOfLarger)
      f.pieceOfLarger = wideShapeAbove(renderer, scene, coarseEye, coarse, first, mask, piece,
                                       range, noise, rng, settings);
    coarse = fine;
  }
  // Last, so that the views above have the same noise with or without it.
  if (settings.fovealStereo) {
    const double refined = fovealDepth(renderer, scene, f, coarse, rightEye, depth, range, noise,
                                       rng, f.stereoPosition, f.stereoError);
    f.stereoDepth = !std::isnan(refined);
    if (f.stereoDepth) depth = refined;
  }
  f.depth = depth;
  f.metresPerColumn = depth * coarse.fieldOfView / coarse.width;
  f.metresPerRow = depth * coarse.verticalFieldOfView / coarse.height;
  return f;
}

}  // namespace somod::runtime::detail
