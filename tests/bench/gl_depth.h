// The paper's route to 2D retinas (section 6.1, Figure 6): an OpenGL Z-buffer render of a
// retina's camera, read back with glReadPixels. Headless: EGL on Mesa (llvmpipe), the
// surfaceless platform or else the first EGL device. Benchmarks only; the runtime ray-traces.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "somod/runtime/model.h"
#include "somod/runtime/retina.h"
#include "somod/runtime/state.h"

namespace somod::bench {

/// An OpenGL 3.3 core context without a window, one static scene uploaded once, and a depth
/// framebuffer that renders and reads back depth images of a retina's camera.
class GlDepthRenderer {
 public:
  /// Creates the context and uploads every part of every instance where `state` puts them.
  /// Throws std::runtime_error naming the EGL or GL call that failed.
  GlDepthRenderer(const runtime::Model& model, const runtime::State& state);
  ~GlDepthRenderer();
  GlDepthRenderer(const GlDepthRenderer&) = delete;
  GlDepthRenderer& operator=(const GlDepthRenderer&) = delete;

  /// Renders the scene from `eye` (x the line of sight, y left, z up) with the retina's
  /// pinhole camera and reads the depth buffer back; `out` gets metres along each pixel's
  /// ray (as RetinaImage::depth: row 0 at the top, +infinity where nothing is within range).
  void render(const Eigen::Isometry3d& eye, const runtime::RetinaSpec& spec, double range,
              std::vector<float>& out);

  /// "llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 (Core Profile) Mesa 22.3.6, surfaceless".
  const std::string& description() const { return description_; }
  std::size_t triangles() const { return triangles_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string description_;
  std::size_t triangles_ = 0;
};

/// How far two depth images are apart, over the pixels both hit.
struct DepthAgreement {
  double maxDifference = 0.0;     ///< metres
  double meanDifference = 0.0;    ///< metres
  double p99Difference = 0.0;     ///< metres
  double coverageMismatch = 0.0;  ///< share of pixels one image hits and the other does not
  std::size_t bothHit = 0;        ///< pixels
};

/// Compares two depth images of the same size (metres, +infinity for nothing).
DepthAgreement compareDepth(const std::vector<float>& a, const std::vector<float>& b);

}  // namespace somod::bench
