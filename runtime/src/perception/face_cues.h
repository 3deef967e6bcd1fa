// Internal: cues of the shape_profile extractor that tell flat faces from curved ones and
// find the top face's outline.
#pragma once

#include <vector>

#include "somod/runtime/perception.h"

namespace somod::runtime::detail {

/// How many values faceCues appends.
int faceCueCount();

/// Appends faceCueCount() values about the region of f within columns [x0, x1] and rows
/// [top, bottom]: fits of the side's grey-level profile (two flat faces against a smooth
/// curve), where and how sharply it steps, and the lower edge of a lit top face per column.
/// Grey levels are divided by the region's own mean, so albedo and light strength drop out.
void faceCues(const Foveal& f, int x0, int x1, int top, int bottom, std::vector<float>& out);

}  // namespace somod::runtime::detail
