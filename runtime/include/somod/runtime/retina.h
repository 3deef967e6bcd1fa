// Simulated retinas: views of the world ray-traced with Embree 3 and shaded by Phong
// illumination, with Gaussian noise — the visual sensing of the paper's section 6.1.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "somod/runtime/export.h"
#include "somod/runtime/model.h"
#include "somod/runtime/random.h"
#include "somod/runtime/state.h"

namespace somod::runtime {

/// How rays are handed to Embree: one at a time, in packets of 4, 8 or 16
/// (rtcIntersect4/8/16), or as one stream (rtcIntersect1M, the default: the fastest here).
/// All give the same pixels.
enum class RayMode { Single, Packet8, Stream, Packet4, Packet16 };

/// "single", "packet4", "packet8", "packet16" or "stream".
SOMOD_RUNTIME_EXPORT const char* rayModeName(RayMode mode);

/// The size and field of view of a retina. Pixels are square: the vertical field of view
/// is fieldOfView * height / width. A 1D retina has height 1: a strip along the eye's
/// horizontal through its line of sight.
struct SOMOD_RUNTIME_EXPORT RetinaSpec {
  int width = 128;                   ///< pixels
  int height = 1;                    ///< pixels
  double fieldOfView = 1.0;          ///< horizontal, radians
  double verticalFieldOfView = 0.0;  ///< radians; 0 for square pixels
  /// Focal length in pixels of the pinhole model, horizontally and vertically.
  double focal() const;
  double verticalFocal() const;
};

/// One retina image, row-major, row 0 at the top, column 0 at the left.
struct SOMOD_RUNTIME_EXPORT RetinaImage {
  int width = 0;
  int height = 0;
  std::vector<float> intensity;  ///< grey level in [0, 1], noise included
  std::vector<float> depth;      ///< metres along each ray; +infinity where nothing is hit
  std::vector<int> instance;     ///< instance hit, -1 for background (ground truth for tests
  std::vector<int> part;         ///< and pictures: perception never reads these two)
  /// What the renderer last rendered into this image, whole, and each pixel's grey level
  /// before noise: a render of the same view into it again (the same scene, eye, retina and
  /// range: an agent's overview strips while it, its eyes and its near objects keep still)
  /// draws only new noise, and leaves depth, instance and part as they are.
  struct Clean {
    std::uint64_t scene = 0;  ///< the scene's id; 0 when nothing is kept
    Iso3 eye = Iso3::Identity();
    RetinaSpec spec;
    double range = 0.0;         ///< metres
    std::vector<double> value;  ///< grey levels before noise, as intensity
  } clean;
  float at(int x, int y = 0) const { return intensity[static_cast<std::size_t>(y * width + x)]; }
  void resize(int w, int h);  ///< and forgets what was rendered
  /// Forgets what was rendered: the next render casts every ray (the renderer's benchmarks).
  void forget() { clean.scene = 0; }
};

/// The direction, in the eye's frame (x forward, y left, z up), of the centre of pixel
/// (x, y): the pinhole model.
SOMOD_RUNTIME_EXPORT Vec3 pixelDirection(const RetinaSpec& spec, double x, double y);

/// Ray-traced views of a model's world. Geometry is uploaded once (one Embree scene per part
/// mesh); a Scene instances the parts of some instances where a state puts them.
class SOMOD_RUNTIME_EXPORT RetinaRenderer {
 public:
  explicit RetinaRenderer(const Model& model);
  ~RetinaRenderer();
  RetinaRenderer(const RetinaRenderer&) = delete;
  RetinaRenderer& operator=(const RetinaRenderer&) = delete;

  /// The parts of some instances, placed as in a state; safe to trace from several threads.
  class Scene;
  /// Deletes a scene (its type is complete only where Embree is).
  struct SOMOD_RUNTIME_EXPORT SceneDeleter {
    void operator()(Scene* scene) const;
  };
  using ScenePtr = std::unique_ptr<Scene, SceneDeleter>;
  /// What a scene may change from the world: lighting, and an affine map applied to each
  /// instance after its pose (training stretches primitives into many proportions).
  struct SceneOptions {
    std::vector<formats::Light> lights;    ///< replaces the world's lights when not empty
    double ambient = -1.0;                 ///< replaces the world's ambient level when >= 0
    std::vector<Eigen::Affine3d> stretch;  ///< per instance listed, world to world
  };
  /// A scene of the given instances (the agent's near objects, say).
  ScenePtr scene(const State& state, const std::vector<int>& instances,
                 const SceneOptions* options = nullptr) const;

  /// Renders a retina seen from `eye` (its x axis the line of sight) up to `range` metres,
  /// adding Gaussian noise of standard deviation `noise` from rng (no noise when null). When
  /// `out` holds this very view already (RetinaImage::clean), only the noise is drawn anew.
  void render(const Scene& scene, const Iso3& eye, const RetinaSpec& spec, double range,
              double noise, Rng* rng, RetinaImage& out, RayMode mode = RayMode::Stream) const;

  /// Renders only columns [x0, x1) and rows [y0, y1) of a retina (a foveal window).
  void renderWindow(const Scene& scene, const Iso3& eye, const RetinaSpec& spec, int x0, int x1,
                    int y0, int y1, double range, double noise, Rng* rng, RetinaImage& out,
                    RayMode mode = RayMode::Stream) const;

  const Model& model() const { return model_; }

 private:
  struct Impl;
  const Model& model_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace somod::runtime
