// Internal: Phong illumination of one surface point by the world's lights.
#pragma once

#include "somod/runtime/model.h"

namespace somod::runtime::detail {

/// Grey level (luminance of the Phong colour, unclamped) of a point with the given unit
/// normal, seen along toViewer (unit). Without lights, one light 3 m above the point.
double phong(const std::vector<formats::Light>& lights, double ambient, const formats::Material& m,
             const Vec3& point, const Vec3& normal, const Vec3& toViewer);

}  // namespace somod::runtime::detail
