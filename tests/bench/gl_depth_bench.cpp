// Our 2D retinas (Embree rays, packets of 8) against the paper's route (an OpenGL Z-buffer
// render read back, EGL on Mesa llvmpipe), the same camera and the same clutter scenes of
// 10, 100 and 1,000 objects, 64x64 to 256x256 px. BM_GlDepth also reports how far its depth
// image is from Embree's (metres, over pixels both hit) and the share of pixels only one of
// them hits (silhouette pixels).
#include <benchmark/benchmark.h>

#include <map>
#include <numeric>

#include "bench_worlds.h"
#include "gl_depth.h"
#include "somod/runtime/retina.h"

namespace somod::bench {
namespace {

constexpr double kRange = 30.0;  // metres

struct Scene {
  std::shared_ptr<const runtime::Model> model;
  runtime::State state;
  std::unique_ptr<runtime::RetinaRenderer> embree;
  runtime::RetinaRenderer::ScenePtr rays;
  explicit Scene(int objects) : model(clutter(objects)), state(runtime::makeState(*model)) {
    embree = std::make_unique<runtime::RetinaRenderer>(*model);
    std::vector<int> all(model->instances.size());
    std::iota(all.begin(), all.end(), 0);
    rays = embree->scene(state, all);
  }
};

Scene& scene(int objects) {
  static std::map<int, std::unique_ptr<Scene>> made;
  auto& s = made[objects];
  if (!s) s = std::make_unique<Scene>(objects);
  return *s;
}

// One OpenGL context at a time (each renderer has its own): the current scene's; null with
// the reason in `error` when EGL or OpenGL cannot make one.
GlDepthRenderer* gl(int objects, std::string& error) {
  static int current = -1;
  static std::unique_ptr<GlDepthRenderer> renderer;
  if (current != objects) {
    renderer.reset();
    current = objects;
    try {
      renderer = std::make_unique<GlDepthRenderer>(*scene(objects).model, scene(objects).state);
    } catch (const std::exception& e) {
      error = e.what();
      current = -1;
    }
  }
  return renderer.get();
}

runtime::RetinaSpec square(int pixels) {
  runtime::RetinaSpec spec;
  spec.width = spec.height = pixels;
  return spec;
}

std::vector<float> embreeDepth(const Scene& s, const runtime::RetinaSpec& spec) {
  runtime::RetinaImage image;
  s.embree->render(*s.rays, clutterEye(true), spec, kRange, 0.0, nullptr, image);
  return image.depth;
}

// Args: objects, pixels per side.
void BM_GlDepth(benchmark::State& bench) {
  const int objects = static_cast<int>(bench.range(0));
  const runtime::RetinaSpec spec = square(static_cast<int>(bench.range(1)));
  std::string error;
  GlDepthRenderer* renderer = gl(objects, error);
  if (!renderer) return bench.SkipWithError(("EGL/OpenGL: " + error).c_str());
  std::vector<float> depth;
  renderer->render(clutterEye(true), spec, kRange, depth);  // llvmpipe compiles its shaders here
  for (auto _ : bench) {
    renderer->render(clutterEye(true), spec, kRange, depth);
    benchmark::DoNotOptimize(depth.data());
  }
  const DepthAgreement a = compareDepth(depth, embreeDepth(scene(objects), spec));
  const double pixels = static_cast<double>(spec.width) * spec.height;
  bench.counters["Mpixels/s"] =
      benchmark::Counter(pixels * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  bench.counters["max_diff_m"] = a.maxDifference;
  bench.counters["mean_diff_m"] = a.meanDifference;
  bench.counters["p99_diff_m"] = a.p99Difference;
  bench.counters["coverage_mismatch"] = a.coverageMismatch;
  bench.counters["both_hit"] = static_cast<double>(a.bothHit);
  bench.SetLabel(renderer->description() + ", " + std::to_string(renderer->triangles()) +
                 " triangles");
}
BENCHMARK(BM_GlDepth)
    ->ArgsProduct({{10, 100, 1000}, {64, 128, 256}})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

// The same camera ray-traced (shading and depth, no noise), for the ratio.
void BM_EmbreeDepth(benchmark::State& bench) {
  const Scene& s = scene(static_cast<int>(bench.range(0)));
  const runtime::RetinaSpec spec = square(static_cast<int>(bench.range(1)));
  runtime::RetinaImage image;
  for (auto _ : bench) {
    image.forget();  // each iteration a render from scratch, not the same view again
    s.embree->render(*s.rays, clutterEye(true), spec, kRange, 0.0, nullptr, image);
    benchmark::DoNotOptimize(image.depth.data());
  }
  const double pixels = static_cast<double>(spec.width) * spec.height;
  bench.counters["Mpixels/s"] =
      benchmark::Counter(pixels * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  bench.SetLabel("Embree 3, packets of 8");
}
BENCHMARK(BM_EmbreeDepth)
    ->ArgsProduct({{10, 100, 1000}, {64, 128, 256}})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

}  // namespace
}  // namespace somod::bench

BENCHMARK_MAIN();
