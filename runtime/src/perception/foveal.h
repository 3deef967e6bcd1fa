// Internal: the saccade to a region and the foveal view of it.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "somod/runtime/features.h"
#include "somod/runtime/perception.h"

namespace somod::runtime::detail {

/// A frame at `origin` whose x axis points along `direction`, y to the left (horizontal)
/// and z up: an eye looking that way without roll.
Iso3 lookingAlong(const Vec3& origin, const Vec3& direction);

/// The registered extractor of that name, made once and shared (null for an unknown name).
const FeatureExtractor* sharedExtractor(const std::string& name);

/// The strip_profile extractor (strip_features.cpp): reads the overview strips, no saccade.
std::unique_ptr<FeatureExtractor> makeStripProfile();

/// The glimpse_profile extractor (glimpse_features.cpp): shape cues of a small foveal view.
std::unique_ptr<FeatureExtractor> makeGlimpseProfile();

/// Samples f(t) for t in [0, 1] at n points, removes their mean, divides them by their
/// deviation (plus 0.02, a grey level near the noise) and appends them to out.
void normalised(const std::function<double(double)>& f, int n, std::vector<float>& out);

/// Row y of the patch at column x (pixel units, clamped to the row), linearly interpolated.
double lerpRow(const RetinaImage& p, int y, double x);

/// Verges on the region and scans it: for 1D retinas a fast vertical scan of strips, first
/// coarse over ±scanHalfHeight at the region's depth to find its extent, then fine across
/// it; for 2D retinas one view around the region's outline.
Foveal foveate(const RetinaRenderer& renderer, const RetinaRenderer::Scene& scene,
               const Iso3& leftEye, const Vec3& rightEye, const Region& region,
               const PipelineSettings& settings, double range, double noise, Rng& rng);

/// Mean absolute difference of rows [y0, y1), columns [x0, x1) of `left` against `right`
/// shifted s columns to the right (left x against right x - s), over the columns whose match
/// is inside `right`; infinity when that is less than half of the window. Block matching of a
/// region (the overview's, the foveal views').
double meanAbsoluteDifference(const RetinaImage& left, const RetinaImage& right, int x0, int x1,
                              int y0, int y1, int s);

/// Where, within ±0.5 of the middle one, the parabola through three costs at neighbouring
/// shifts has its least value (the middle cost the least of them); 0 when they are flat or
/// not finite. Sub-pixel refinement of a best shift.
double parabolaOffset(double a, double b, double c);

/// The depth of the region in focus (metres along the left eye's line of sight through the
/// centre of its silhouette's box) from both eyes' foveal views: the right eye, at rightEye,
/// verges on the point f.eye fixates at `depth` (the overview's) and renders up to 16 rows
/// of `spec` across the middle of the silhouette's box. Those rows of the box, widened by a
/// few columns, are matched against the right view by the mean absolute difference at each shift
/// (those of depths from `depth` / 2 to `depth` * 2), the best refined by a parabola, and
/// triangulated: `position` gets that point and `error` half the distance between the points
/// at that disparity ±0.5 px. NaN (and neither set) when there is no silhouette, the best shift
/// is at the end of the search, or the depth found is outside that range.
double fovealDepth(const RetinaRenderer& renderer, const RetinaRenderer::Scene& scene,
                   const Foveal& f, const RetinaSpec& spec, const Vec3& rightEye, double depth,
                   double range, double noise, Rng& rng, Vec3& position, double& error);

}  // namespace somod::runtime::detail
