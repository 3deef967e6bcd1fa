#include "silhouette_cues.h"

#include <algorithm>
#include <cmath>

#include "foveal.h"

namespace somod::runtime::detail {

int Extent::rowAt(double t) const {
  return std::clamp(static_cast<int>(std::lround(bottom - t * (bottom - top))), top, bottom);
}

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
  e.x0 = p.width;
  for (int y = 0; y < p.height; ++y)
    if (e.left[static_cast<std::size_t>(y)] >= 0) {
      e.maxWidth = std::max(e.maxWidth, e.right[static_cast<std::size_t>(y)] -
                                            e.left[static_cast<std::size_t>(y)] + 1);
      e.x0 = std::min(e.x0, e.left[static_cast<std::size_t>(y)]);
      e.x1 = std::max(e.x1, e.right[static_cast<std::size_t>(y)]);
    }
  e.r0 = e.top + (e.bottom - e.top + 1) * 3 / 10;
  e.r1 = std::max(e.r0 + 1, e.bottom + 1 - (e.bottom - e.top + 1) / 10);
  return e;
}

void sizeCues(const Foveal& f, const Extent& e, std::vector<float>& out) {
  const double height = (e.bottom - e.top + 1) * f.metresPerRow;
  const double width = e.maxWidth * f.metresPerColumn;
  out.push_back(static_cast<float>(std::log(std::max(height, 1e-3))));
  out.push_back(static_cast<float>(std::log(std::max(width, 1e-3))));
  out.push_back(static_cast<float>(std::log(std::max(height, 1e-3) / std::max(width, 1e-3))));
  out.push_back(f.clippedTop ? 1.0f : 0.0f);
  out.push_back(f.clippedBottom ? 1.0f : 0.0f);
}

void widthProfile(const Extent& e, int n, std::vector<float>& out) {
  // The outline from bottom (t = 0) to top (t = 1): each row's left and right edges about the
  // region's middle, relative to the widest row (a cone tapers, a prism's top comes to a
  // point, a sphere rounds).
  double centre = 0;
  int rows = 0;
  for (int y = e.top; y <= e.bottom; ++y)
    if (e.left[static_cast<std::size_t>(y)] >= 0) {
      centre += 0.5 * (e.left[static_cast<std::size_t>(y)] + e.right[static_cast<std::size_t>(y)]);
      ++rows;
    }
  centre /= std::max(rows, 1);
  for (int i = 0; i < n; ++i) {
    const int y = e.rowAt(n == 1 ? 0.5 : static_cast<double>(i) / (n - 1));
    const int l = e.left[static_cast<std::size_t>(y)];
    const double half = 0.5 * e.maxWidth;
    out.push_back(l < 0 ? 0.0f : static_cast<float>((centre - l + 0.5) / half));
    out.push_back(
        l < 0 ? 0.0f
              : static_cast<float>((e.right[static_cast<std::size_t>(y)] + 0.5 - centre) / half));
  }
}

void shadeProfiles(const Foveal& f, const Extent& e, int n, std::vector<float>& out) {
  const RetinaImage& p = f.patch;
  for (double h : {0.25, 0.5, 0.75}) {
    const int y = e.rowAt(h);
    const int l = std::max(e.left[static_cast<std::size_t>(y)], 0),
              r = std::max(e.right[static_cast<std::size_t>(y)], l);
    normalised([&](double t) { return lerpRow(p, y, l + t * (r - l)); }, n, out);
  }
  const int mid = (std::max(e.left[static_cast<std::size_t>(e.rowAt(0.5))], 0) +
                   std::max(e.right[static_cast<std::size_t>(e.rowAt(0.5))], 0)) /
                  2;
  normalised([&](double t) { return p.at(mid, e.rowAt(t)); }, n, out);
}

void sideCues(const Foveal& f, const Extent& e, int n, std::vector<float>& out) {
  // The sides' grey level across the region, averaged down the middle rows (where side faces
  // are): flat faces give steps, curved ones smooth slopes; averaging beats the noise.
  const RetinaImage& p = f.patch;
  const int x0 = e.x0, x1 = e.x1;
  std::vector<double> side(static_cast<std::size_t>(x1 - x0 + 1), 0.0);
  std::vector<int> count(side.size(), 0);
  for (int y = e.r0; y < e.r1; ++y)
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
      n, out);
  double steepest = 0, bend = 0;
  for (std::size_t i = 1; i + 1 < side.size(); ++i) {
    steepest = std::max(steepest, std::abs(side[i + 1] - side[i]));
    bend += std::abs(side[i + 1] - 2 * side[i] + side[i - 1]);
  }
  const double range = *std::max_element(side.begin(), side.end()) -
                       *std::min_element(side.begin(), side.end()) + 0.02;
  out.push_back(static_cast<float>(steepest / range));
  out.push_back(static_cast<float>(bend / range / std::max<std::size_t>(side.size(), 1)));
  // How well two flat faces explain the side profile (a box or prism) against a smooth curve
  // (a cylinder, cone or sphere): residual of the best two-step fit, relative.
  const std::size_t m = side.size();
  double best = 1e18, total = 0, mean = 0;
  for (double v : side) mean += v;
  mean /= std::max<std::size_t>(m, 1);
  for (double v : side) total += (v - mean) * (v - mean);
  for (std::size_t cut = 1; cut < m; ++cut) {
    double a = 0, b = 0;
    for (std::size_t i = 0; i < cut; ++i) a += side[i];
    for (std::size_t i = cut; i < m; ++i) b += side[i];
    a /= static_cast<double>(cut);
    b /= static_cast<double>(m - cut);
    double r = 0;
    for (std::size_t i = 0; i < m; ++i)
      r += (side[i] - (i < cut ? a : b)) * (side[i] - (i < cut ? a : b));
    best = std::min(best, r);
  }
  out.push_back(static_cast<float>(m > 1 ? best / (total + 1e-4) : 0.0));
}

void contourCues(const Foveal& f, const Extent& e, int n, std::vector<float>& out) {
  // The top and bottom outlines across the region: the topmost and bottommost region row of
  // each column, relative to the region's height (a cylinder's top is an elliptic arc, a
  // box's or a prism's straight edges meeting at corners).
  const int width = f.patch.width;
  for (int k = 0; k < n; ++k) {
    const int x =
        e.x0 + static_cast<int>(std::lround(static_cast<double>(k) * (e.x1 - e.x0) / (n - 1)));
    int top = -1, bottom = -1;
    for (int y = e.top; y <= e.bottom; ++y)
      if (f.mask[static_cast<std::size_t>(y * width + x)]) {
        if (top < 0) top = y;
        bottom = y;
      }
    const double h = std::max(1, e.bottom - e.top);
    out.push_back(top < 0 ? 0.5f : static_cast<float>((top - e.top) / h));
    out.push_back(bottom < 0 ? 0.5f : static_cast<float>((e.bottom - bottom) / h));
  }
}

void litTopCue(const Foveal& f, const Extent& e, std::vector<float>& out) {
  const RetinaImage& p = f.patch;
  double upper = 0, middle = 0;
  int nu = 0, nm = 0;
  const int band = std::max(1, (e.bottom - e.top + 1) / 10);
  for (int y = e.top; y <= e.bottom; ++y)
    for (int x = e.x0; x <= e.x1; ++x) {
      if (!f.mask[static_cast<std::size_t>(y * p.width + x)]) continue;
      if (y < e.top + band) {
        upper += p.at(x, y);
        ++nu;
      } else if (y >= e.r0 && y < e.r1) {
        middle += p.at(x, y);
        ++nm;
      }
    }
  out.push_back(static_cast<float>((nu ? upper / nu : 0.0) / ((nm ? middle / nm : 0.0) + 0.05)));
}

}  // namespace somod::runtime::detail
