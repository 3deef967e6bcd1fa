// Internal: the saccade to a region and the foveal view of it.
#pragma once

#include "somod/runtime/perception.h"

namespace somod::runtime::detail {

/// Verges on the region and scans it: for 1D retinas a fast vertical scan of strips, first
/// coarse over ±scanHalfHeight at the region's depth to find its extent, then fine across
/// it; for 2D retinas one view around the region's outline.
Foveal foveate(const RetinaRenderer& renderer, const RetinaRenderer::Scene& scene,
               const Iso3& leftEye, const Region& region, const PipelineSettings& settings,
               double range, double noise, Rng& rng);

}  // namespace somod::runtime::detail
