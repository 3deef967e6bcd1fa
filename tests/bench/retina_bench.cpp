// Retina rendering by Embree query mode: 1D strips of 64, 128 and 256 px and 2D images of
// 64x64, 128x128 and 256x256 px, rays one by one, in packets of 4, 8 or 16
// (rtcIntersect4/8/16) or as one stream (rtcIntersect1M), in scenes of 10, 100 and 1,000 near
// objects (bench_worlds.h). Shading (Phong) and noise are included, as perception renders them.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <numeric>

#include "bench_worlds.h"
#include "somod/runtime/retina.h"
#include "somod/runtime/state.h"

namespace somod::runtime {
namespace {

/// A clutter world, its state, a renderer and a scene of every object, built once per size.
struct Clutter {
  std::shared_ptr<const Model> model;
  State state;
  std::unique_ptr<RetinaRenderer> renderer;
  RetinaRenderer::ScenePtr scene;
  explicit Clutter(int objects) : model(bench::clutter(objects)), state(makeState(*model)) {
    renderer = std::make_unique<RetinaRenderer>(*model);
    std::vector<int> all(model->instances.size());
    std::iota(all.begin(), all.end(), 0);
    scene = renderer->scene(state, all);
  }
};

const Clutter& clutter(int objects) {
  static std::map<int, std::unique_ptr<Clutter>> made;
  auto& c = made[objects];
  if (!c) c = std::make_unique<Clutter>(objects);
  return *c;
}

// Args: width, height (1 for a strip), objects, ray mode.
void BM_Retina(benchmark::State& bench) {
  const Clutter& c = clutter(static_cast<int>(bench.range(2)));
  RetinaSpec spec;
  spec.width = static_cast<int>(bench.range(0));
  spec.height = static_cast<int>(bench.range(1));
  const auto mode = static_cast<RayMode>(bench.range(3));
  RetinaImage image;
  Rng rng(3);
  for (auto _ : bench) {
    image.forget();  // each iteration a render from scratch, not the same view again
    c.renderer->render(*c.scene, bench::clutterEye(spec.height > 1), spec, 30.0, 0.02, &rng, image,
                       mode);
    benchmark::DoNotOptimize(image.intensity.data());
  }
  std::size_t hit = 0;
  for (float d : image.depth) hit += std::isfinite(d) ? 1 : 0;
  const double rays = static_cast<double>(spec.width) * spec.height;
  bench.counters["Mrays/s"] =
      benchmark::Counter(rays * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  bench.counters["hit_share"] = static_cast<double>(hit) / rays;
  bench.SetLabel(std::to_string(spec.width) + "x" + std::to_string(spec.height) + " px, " +
                 std::to_string(bench.range(2)) + " objects, " + rayModeName(mode));
}
BENCHMARK(BM_Retina)
    ->ArgsProduct({{64, 128, 256}, {1}, {10, 100, 1000}, {0, 3, 1, 4, 2}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Retina)
    ->ArgsProduct({{64}, {64}, {10, 100, 1000}, {0, 3, 1, 4, 2}})
    ->ArgsProduct({{128}, {128}, {10, 100, 1000}, {0, 3, 1, 4, 2}})
    ->ArgsProduct({{256}, {256}, {10, 100, 1000}, {0, 3, 1, 4, 2}})
    ->Unit(benchmark::kMicrosecond);

// Building the scene of a look (instancing the near objects where the state puts them),
// which perception does once per agent per tick before its rays.
void BM_RetinaScene(benchmark::State& bench) {
  const Clutter& c = clutter(static_cast<int>(bench.range(0)));
  std::vector<int> all(c.model->instances.size());
  std::iota(all.begin(), all.end(), 0);
  for (auto _ : bench) benchmark::DoNotOptimize(c.renderer->scene(c.state, all));
  bench.SetLabel(std::to_string(bench.range(0)) + " objects");
}
BENCHMARK(BM_RetinaScene)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace somod::runtime

BENCHMARK_MAIN();
