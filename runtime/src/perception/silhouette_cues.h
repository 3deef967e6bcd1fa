// Internal: groups of cues read from the silhouette in focus (its mask and grey levels), shared
// by the shape_profile and glimpse_profile extractors. Each appends its values to out.
#pragma once

#include <vector>

#include "somod/runtime/perception.h"

namespace somod::runtime::detail {

/// The mask's rows: per row its leftmost and rightmost pixel (-1 when empty), the first and
/// last row that has any, and the widest row's width in pixels.
struct Extent {
  int top = -1, bottom = -1;
  std::vector<int> left, right;
  int maxWidth = 0;
  int x0 = 0, x1 = 0;  ///< the columns the mask spans (with top >= 0)
  int r0 = 0, r1 = 0;  ///< the middle rows [r0, r1): from 3/10 of the height to 9/10
  /// The mask row at height t of the silhouette (0 its bottom row, 1 its top).
  int rowAt(double t) const;
};
Extent extent(const Foveal& f);

/// 5 values: the physical height and width (metres, as logarithms), their ratio's logarithm,
/// and whether the view clipped the silhouette's top and its bottom.
void sizeCues(const Foveal& f, const Extent& e, std::vector<float>& out);

/// 2 n values: at n heights from bottom to top, the row's left and right edges about the
/// silhouette's mean centre, relative to half the widest row.
void widthProfile(const Extent& e, int n, std::vector<float>& out);

/// 4 n values: grey levels across the silhouette at a quarter, half and three quarters of its
/// height and down its middle column, n samples each, normalised.
void shadeProfiles(const Foveal& f, const Extent& e, int n, std::vector<float>& out);

/// n + 3 values: the side faces' grey level across the silhouette averaged down the middle
/// rows (n samples, normalised), its steepest step and its bend, and how well two flat faces
/// explain it (the residual of the best two-step fit, relative).
void sideCues(const Foveal& f, const Extent& e, int n, std::vector<float>& out);

/// 2 n values: at n columns across the silhouette, its topmost and bottommost row relative to
/// its height.
void contourCues(const Foveal& f, const Extent& e, int n, std::vector<float>& out);

/// 1 value: the grey level of the top tenth of rows against the middle rows (a lit top face).
void litTopCue(const Foveal& f, const Extent& e, std::vector<float>& out);

/// How many values the six groups above append together at these samples.
constexpr int silhouetteCueCount(int width, int shade, int side, int contour) {
  return 5 + 2 * width + 4 * shade + side + 3 + 2 * contour + 1;
}

}  // namespace somod::runtime::detail
