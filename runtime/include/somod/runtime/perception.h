// Local perception (the paper's sections 4, 6 and 6.1): stereo retinas, candidate regions,
// attention with a saccade to one region, its foveal view and its features.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "somod/runtime/export.h"
#include "somod/runtime/perceiver.h"
#include "somod/runtime/retina.h"

namespace somod::runtime {

/// The settings of the perception pipeline. A trained model stores them, and a world whose
/// agents perceive differently cannot use that model.
struct SOMOD_RUNTIME_EXPORT PipelineSettings {
  RetinaSpec retina;                        ///< each eye's overview retina
  std::string extractor = "shape_profile";  ///< feature extractor (see features.h)
  double threshold = 0.04;                  ///< grey level above the background that is an object
  double edge = 0.35;            ///< grey-level step between neighbours that splits regions
  double depthStep = 0.10;       ///< metres: a larger jump in depth splits regions
  int fovealColumns = 32;        ///< columns of the foveal view
  int fovealRows = 48;           ///< rows of the foveal view
  double scanHalfHeight = 0.35;  ///< metres above and below the fixation point first scanned
  /// Whether the region's depth, and so its size in metres, comes from both eyes' foveal
  /// views (true) or from the overview retinas' disparity only (models made before 18
  /// December 2026).
  bool fovealStereo = true;
  /// Whether a 1D retina's fine foveal view widens about its centre while the silhouette runs
  /// off its sides (true), or keeps the columns the coarse rows framed, which can miss the
  /// widest part of an object between two of them (models made before 22 December 2026).
  bool widenFovea = true;
  bool operator==(const PipelineSettings& o) const;
  bool operator!=(const PipelineSettings& o) const { return !(*this == o); }
  /// "1d 128 px, 1 rad, shape_profile[, foveal stereo]", for messages.
  std::string describe() const;
};

/// One candidate region of the left overview retina: a run of object pixels (1D) or a blob
/// (2D), split at grey-level edges and depth jumps.
struct Region {
  int x0 = 0, x1 = 0;            ///< columns [x0, x1)
  int y0 = 0, y1 = 1;            ///< rows [y0, y1)
  double disparity = 0.0;        ///< pixels, left minus right, at the region's centre
  double depth = 0.0;            ///< metres along the left eye's ray through the centre
  Vec3 position = Vec3::Zero();  ///< triangulated world point of the centre
  double error = 0.0;            ///< metres: the position's change for half a pixel of disparity
  bool besideObject = false;     ///< object pixels at a similar depth on its left or right
  /// A few pixels of a 1D region that stand out from the face around them (a handle on a
  /// door leaf): a candidate part, listed besides the region that holds it.
  bool inset = false;
};

/// The region in focus after the saccade: both eyes verged on it, a foveal view of it (for
/// 1D retinas, a fast vertical scan of strips across it).
struct Foveal {
  RetinaImage patch;                ///< fovealRows x fovealColumns, row 0 at the top
  std::vector<unsigned char> mask;  ///< 1 where the region is, same layout
  double metresPerColumn = 0.0;     ///< at the region's depth
  double metresPerRow = 0.0;
  /// Metres along the line of sight to the region: from the foveal views' disparity when
  /// fovealDepth() found a match (stereoDepth), else the overview's.
  double depth = 0.0;
  bool stereoDepth = false;
  /// With stereoDepth: the world point of the silhouette's centre triangulated from both
  /// eyes' foveal views, and its error (metres: half the distance between the points at the
  /// disparity found ±0.5 px of the foveal view).
  Vec3 stereoPosition = Vec3::Zero();
  double stereoError = 0.0;
  bool clippedTop = false, clippedBottom = false;  ///< the region runs past the view
  bool attachedAbove = false;  ///< object pixels continue right above the region
  /// The strip crossed a narrow piece of a shape much wider above it (a chair's leg under
  /// its seat): what is classified is the whole shape, what was looked at is a part of it.
  bool pieceOfLarger = false;
  /// The region was an inset and its grey-level edges closed it off: what is classified is
  /// the inset alone, a part of what holds it.
  bool inset = false;
  Iso3 eye = Iso3::Identity();  ///< the left eye after the saccade
  /// False when the extractor reads the overview (ExtractorManifest::foveal false): no
  /// saccade, the patch is the left overview retina's row through the region's middle, the
  /// mask the region's columns of it, and pixelDepth each pixel's metres along its ray from
  /// the overview's disparity (NaN where unmatched).
  bool saccade = true;
  std::vector<float> pixelDepth;
};

/// The region in focus, its foveal view and its features.
struct Observation {
  Region region;
  Foveal fovea;
  std::vector<float> features;
  double featureSeconds = 0.0;  ///< how long the extractor took (wall-clock seconds)
  int truthInstance = -1;       ///< what is really there (training labels and evaluation only)
  int truthPart = -1;
};

/// One look of a pair of eyes.
struct Look {
  RetinaImage left, right;       ///< the overview retinas
  std::vector<float> disparity;  ///< pixels, per pixel of the left retina; NaN where unknown
  std::vector<Region> regions;
  int focus = -1;  ///< index of the attended region, -1 when none
  std::optional<Observation> observation;
};

/// Chooses which region to attend (its index), or -1 for none.
using AttentionPolicy = std::function<int(const std::vector<Region>&)>;

/// The default policy: the region nearest the centre of the retina, insets left out.
SOMOD_RUNTIME_EXPORT int attendNearestCentre(const std::vector<Region>& regions, int width,
                                             int height);

/// Whether the foveal view holds enough of a silhouette to classify: at least half a column
/// of it (fovealRows / 2 pixels; 3 pixels of the strip without a saccade). Less is a speck of noise
/// in the strip, or an object too dim to stand out of the noise; a look at it extracts no features
/// and classifies nothing.
SOMOD_RUNTIME_EXPORT bool recognisable(const Foveal& fovea, const PipelineSettings& settings);

/// Senses once: renders both overview retinas (noise from rng), matches them into disparity,
/// splits the left one into regions, attends the one the policy picks, saccades to it and
/// extracts its features with the pipeline's extractor (none when it is not recognisable()).
/// It is overview() then attend() with the policy's choice.
SOMOD_RUNTIME_EXPORT Look look(const RetinaRenderer& renderer, const RetinaRenderer::Scene& scene,
                               const EyePoses& eyes, const PipelineSettings& settings, double range,
                               double noise, Rng& rng, const AttentionPolicy& policy);

/// The first half of look(): both overview retinas, their disparity and the regions of the
/// left one; nothing attended (focus -1).
SOMOD_RUNTIME_EXPORT Look overview(const RetinaRenderer& renderer,
                                   const RetinaRenderer::Scene& scene, const EyePoses& eyes,
                                   const PipelineSettings& settings, double range, double noise,
                                   Rng& rng);
/// The same into `out`, whose buffers are reused (a retina of the same size allocates
/// nothing): what an agent that looks every tick calls. Whatever `out` held is replaced.
SOMOD_RUNTIME_EXPORT void overview(const RetinaRenderer& renderer,
                                   const RetinaRenderer::Scene& scene, const EyePoses& eyes,
                                   const PipelineSettings& settings, double range, double noise,
                                   Rng& rng, Look& out);

/// The second half: attends look.regions[focus] (none when focus is -1 or out of range),
/// saccades to it and extracts its features. With `rng` where overview() left it, the look
/// is the one look() makes with a policy choosing `focus`.
SOMOD_RUNTIME_EXPORT void attend(Look& look, int focus, const RetinaRenderer& renderer,
                                 const RetinaRenderer::Scene& scene, const EyePoses& eyes,
                                 const PipelineSettings& settings, double range, double noise,
                                 Rng& rng);

/// Whether a region of a strip may be a speck of noise rather than an object: at most two
/// pixels wide, not an inset, and its brightest grey level, smoothed as the regions are ([1 2
/// 1] / 4), less than two deviations of the smoothed noise (0.61 noise) above the threshold.
/// Never without noise, nor in a 2D retina. The retina perceiver attends such a region only
/// when one of the two ticks before showed it too (perception.md, "Specks of noise").
SOMOD_RUNTIME_EXPORT bool mayBeNoise(const RetinaImage& left, const Region& region,
                                     const PipelineSettings& settings, double noise);

/// Disparity of each pixel of a left strip against a right strip by block matching (sum of
/// absolute differences over `window` pixels, shifts within ±maxShift, sub-pixel by a
/// parabola); NaN where the left pixel is background or the match is flat.
SOMOD_RUNTIME_EXPORT std::vector<float> stripDisparity(const float* left, const float* right,
                                                       int width, int window, int maxShift,
                                                       double threshold);
/// The same into out[0, width), with `cost` as scratch (resized to 3 (2 maxShift + 1)).
SOMOD_RUNTIME_EXPORT void stripDisparity(const float* left, const float* right, int width,
                                         int window, int maxShift, double threshold, float* out,
                                         std::vector<double>& cost);

/// Where two rays pass nearest each other: the parameters along each (in units of its
/// direction; negative behind its origin). False when they are parallel.
SOMOD_RUNTIME_EXPORT bool nearestParameters(const Vec3& originA, const Vec3& dirA,
                                            const Vec3& originB, const Vec3& dirB, double& alongA,
                                            double& alongB);

/// The world point nearest to two rays (the eyes' lines of sight through a matched pixel).
SOMOD_RUNTIME_EXPORT Vec3 triangulate(const Vec3& originA, const Vec3& dirA, const Vec3& originB,
                                      const Vec3& dirB);

/// Each eye's frame (x the line of sight, y left, z up), from the eyes' poses.
SOMOD_RUNTIME_EXPORT Iso3 leftEyeFrame(const EyePoses& eyes);
SOMOD_RUNTIME_EXPORT Iso3 rightEyeFrame(const EyePoses& eyes);

}  // namespace somod::runtime
