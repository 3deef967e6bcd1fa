// Internal: the smoothing of grey levels the overview's regions are found on.
#pragma once

#include <algorithm>

#include "somod/runtime/retina.h"

namespace somod::runtime::detail {

/// Pixel (x, y)'s grey level smoothed along its row by a [1 2 1] / 4 kernel, the ends of the
/// row repeated.
inline float smoothedGrey(const RetinaImage& img, int x, int y) {
  const int l = std::max(0, x - 1), r = std::min(img.width - 1, x + 1);
  return 0.25f * img.at(l, y) + 0.5f * img.at(x, y) + 0.25f * img.at(r, y);
}

}  // namespace somod::runtime::detail
