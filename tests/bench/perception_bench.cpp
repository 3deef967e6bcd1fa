// Perception speed: rays per second by Embree query mode, one agent's perception step (two
// retinas, disparity, regions, saccade and foveal scan, features, classification) with 1D
// strips and 2D images, and classifier predictions.
#include <benchmark/benchmark.h>

#include <stdexcept>

#include "bench_worlds.h"
#include "somod/runtime/compile.h"
#include "somod/runtime/features.h"
#include "somod/runtime/perceivers.h"
#include "somod/runtime/perception.h"
#include "somod/runtime/retina.h"
#include "somod/runtime/step.h"
#include "somod/runtime/training.h"

namespace somod::runtime {
namespace {

// The paper's grasp world seen from where its agent starts, its head as on the sixth tick of
// the sample run of 17 December (pan 0.06 rad, tilt -0.19 rad): the cylinder in focus and
// recognised. A fixed view, so that a change to perception does not move the scene the
// figures are of (they were of the first tick whose look recognised an object, which moved
// with every change to what the agent remembers).
struct GraspScene {
  std::shared_ptr<const Model> model;
  State state;
  GraspScene() {
    CompileResult r = compileWorldFile(std::string(SOMOD_SAMPLES_DIR) + "/worlds/grasp.world.json");
    if (!r.ok()) throw std::runtime_error("grasp world does not compile");
    model = r.model;
    state = makeState(*model);
    formats::Diagnostics d;
    auto oracle = makePerceivers(*model, "oracle", d);
    auto perceivers = makePerceivers(*model, "retina", d);
    if (!oracle || !perceivers) throw std::runtime_error("no oracle or retina perceiver");
    while (state.tick < 6) step(*model, state, *oracle);  // near lists; nothing moves yet
    AgentState& a = state.agents[0];
    a.x = -1.0;  // metres
    a.y = a.z = a.yaw = 0.0;
    a.pan = 0.06;                   // radians
    a.tilt = -0.18999999999999992;  // as the run left it, to the last bit
    a.vergence = 0.021665819118322705;
    Rng rng(7);  // the benchmarks' noise
    const RetinaPerceiver::Glance g =
        static_cast<const RetinaPerceiver&>(perceivers->of(0)).glance(*model, state, 0, rng, {});
    if (!g.percept || g.percept->classIndex < 0 ||
        g.percept->instance != g.look.observation->truthInstance)
      throw std::runtime_error("the fixed view does not recognise what it attends");
  }
};

const GraspScene& grasp() {
  static const GraspScene scene;
  return scene;
}

std::vector<int> nearOf(const State& s) {
  std::vector<int> out;
  for (const auto& [instance, distance] : s.agents[0].near) out.push_back(instance);
  return out;
}

// One retina of width x height rendered from the agent's left eye; arg 2 is the ray mode.
void BM_Rays(benchmark::State& bench) {
  const GraspScene& g = grasp();
  const RetinaRenderer renderer(*g.model);
  const auto scene = renderer.scene(g.state, nearOf(g.state));
  RetinaSpec spec;
  spec.width = static_cast<int>(bench.range(0));
  spec.height = static_cast<int>(bench.range(1));
  const auto mode = static_cast<RayMode>(bench.range(2));
  const Iso3 eye = leftEyeFrame(eyePoses(*g.model, g.state, 0));
  RetinaImage image;
  Rng rng(3);
  for (auto _ : bench) {
    image.forget();  // each iteration a render from scratch, not the same view again
    renderer.render(*scene, eye, spec, 6.0, 0.02, &rng, image, mode);
    benchmark::DoNotOptimize(image.intensity.data());
  }
  const double rays = static_cast<double>(spec.width) * spec.height;
  bench.counters["Mrays"] =
      benchmark::Counter(rays * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  bench.SetLabel(rayModeName(mode));
}
BENCHMARK(BM_Rays)
    ->ArgsProduct({{128}, {1}, {0, 3, 1, 4, 2}})
    ->ArgsProduct({{64}, {64}, {0, 3, 1, 4, 2}})
    ->ArgsProduct({{256}, {256}, {0, 3, 1, 4, 2}});

// A model trained at setup on 12 views per class for 20 epochs: the benchmarks that use one
// time its pipeline (rays, extractor) or its layout (forward passes), not its accuracy.
std::shared_ptr<const PerceptionModel> quickModel(const GraspScene& g, TrainingOptions options,
                                                  std::string& error) {
  options.views = 12;
  options.classifierOptions.iterations = 20;
  return bench::trainedOn(*g.model, options, error);
}

// One prediction per iteration, of the features of what the grasp world's agent attends.
void predictions(benchmark::State& bench, const GraspScene& g,
                 const std::shared_ptr<const PerceptionModel>& classifier,
                 const std::string& label) {
  const RetinaPerceiver perceiver(*g.model, classifier);
  Rng rng(7);
  const RetinaPerceiver::Glance glance = perceiver.glance(*g.model, g.state, 0, rng, {});
  if (!glance.look.observation) return bench.SkipWithError("nothing in focus");
  const std::vector<float>& features = glance.look.observation->features;
  for (auto _ : bench) benchmark::DoNotOptimize(classifier->predict(features).label);
  bench.SetLabel(label + ", " + std::to_string(features.size()) + " features");
}

// The whole perception step of one agent with an object in view and nothing remembered
// (so the saccade, foveal scan, features and classifier always run).
void perceptionStep(benchmark::State& bench, const Model& model,
                    const std::shared_ptr<const PerceptionModel>& classifier) {
  const GraspScene& g = grasp();
  const RetinaPerceiver perceiver(model, classifier);
  int recognised = 0;
  for (auto _ : bench) {
    Rng rng(7);
    const RetinaPerceiver::Glance glance = perceiver.glance(model, g.state, 0, rng, {});
    recognised += glance.percept && glance.percept->classIndex >= 0 ? 1 : 0;
    benchmark::DoNotOptimize(glance.prediction.confidence);
  }
  bench.counters["recognised"] = benchmark::Counter(recognised, benchmark::Counter::kAvgIterations);
}

void BM_PerceptionStep1D(benchmark::State& bench) {
  const GraspScene& g = grasp();
  formats::Diagnostics d;
  const std::shared_ptr<const PerceptionModel> classifier =
      PerceptionModel::load(perceptionModelFile(*g.model, 0), d);
  if (!classifier) return bench.SkipWithError("no 1d model");
  perceptionStep(bench, *g.model, classifier);
  bench.SetLabel("two 128 px strips, " + classifier->kind());
}
BENCHMARK(BM_PerceptionStep1D)->Unit(benchmark::kMicrosecond);

// The same step with the agent's head turned a little differently each time (eight turns of
// up to 0.02 rad, in turn): the foveal views change from look to look as in a run, so the
// renderer's per-thread ray directions help the overview strips only.
void BM_PerceptionStep1DVaried(benchmark::State& bench) {
  const GraspScene& g = grasp();
  formats::Diagnostics d;
  const std::shared_ptr<const PerceptionModel> classifier =
      PerceptionModel::load(perceptionModelFile(*g.model, 0), d);
  if (!classifier) return bench.SkipWithError("no 1d model");
  const RetinaPerceiver perceiver(*g.model, classifier);
  std::vector<State> states(8, g.state);
  for (std::size_t k = 0; k < states.size(); ++k)
    states[k].agents[0].pan += 0.005 * (static_cast<double>(k) - 3.5);  // radians
  std::size_t k = 0;
  int recognised = 0;
  for (auto _ : bench) {
    Rng rng(7);
    const RetinaPerceiver::Glance glance =
        perceiver.glance(*g.model, states[k++ % states.size()], 0, rng, {});
    recognised += glance.percept && glance.percept->classIndex >= 0 ? 1 : 0;
    benchmark::DoNotOptimize(glance.prediction.confidence);
  }
  bench.counters["recognised"] = benchmark::Counter(recognised, benchmark::Counter::kAvgIterations);
  bench.SetLabel("two 128 px strips, " + classifier->kind() + ", eight head turns");
}
BENCHMARK(BM_PerceptionStep1DVaried)->Unit(benchmark::kMicrosecond);

// The foveal view of a benchmark's args: arg 0 columns, arg 1 rows, arg 2 foveal stereo (1)
// or the overview's depth (0); the label's words for it.
std::string fovealArgs(const benchmark::State& bench, PipelineSettings& pipeline) {
  pipeline.fovealColumns = static_cast<int>(bench.range(0));
  pipeline.fovealRows = static_cast<int>(bench.range(1));
  pipeline.fovealStereo = bench.range(2) != 0;
  return "fovea " + std::to_string(bench.range(0)) + "x" + std::to_string(bench.range(1)) +
         (pipeline.fovealStereo ? ", foveal stereo" : ", depth from the overview");
}

// The same step with foveal views of other sizes (`somod train --fovea`; arg 0 columns, arg 1
// rows), with or without foveal stereo (arg 2: 1 or 0, `--fovea-depth stereo|overview`): a
// model for each is trained at setup on a few views (its accuracy does not matter here, only
// how many rays the look casts and how large a view the extractor reads).
void BM_PerceptionStep1DFovea(benchmark::State& bench) {
  const GraspScene& g = grasp();
  TrainingOptions options;
  const std::string fovea = fovealArgs(bench, options.pipeline);
  options.classifierOptions.hidden = {40};  // one network, as performance.md's figures
  std::string error;
  const std::shared_ptr<const PerceptionModel> classifier = quickModel(g, options, error);
  if (!classifier) return bench.SkipWithError(error.c_str());
  perceptionStep(bench, *g.model, classifier);
  bench.SetLabel("two 128 px strips, " + fovea);
}
BENCHMARK(BM_PerceptionStep1DFovea)
    ->Args({32, 48, 1})
    ->Args({32, 48, 0})
    ->Args({24, 32, 1})
    ->Args({16, 24, 1})
    ->Args({16, 16, 1})
    ->Unit(benchmark::kMicrosecond);

// The paper's own case: the region in focus classified from the overview strips themselves
// (`somod train --extractor strip_profile`: no saccade, no ray beyond the two strips). The
// model is trained at setup: arg 0, one network of 40 hidden units; 1, the default committee
// (a network of 40 and one of 60 and 30).
void BM_PerceptionStep1DStrips(benchmark::State& bench) {
  const GraspScene& g = grasp();
  TrainingOptions options;
  options.pipeline.extractor = "strip_profile";
  options.views = 300;  // a few seconds: the strips render fast (enough to be confident here)
  if (bench.range(0) == 0) options.classifierOptions.hidden = {40};
  std::string error;
  const std::shared_ptr<const PerceptionModel> classifier =
      bench::trainedOn(*g.model, options, error);
  if (!classifier) return bench.SkipWithError(error.c_str());
  perceptionStep(bench, *g.model, classifier);
  bench.SetLabel(std::string("two 128 px strips, strip_profile, no saccade, ") +
                 (bench.range(0) == 0 ? "mlp 40" : "mlp 40/60,30"));
}
BENCHMARK(BM_PerceptionStep1DStrips)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The fast look (`somod train --extractor glimpse_profile`): a saccade, one column through the
// region, one small foveal view, read with no image filtering. The model (the default
// committee) is trained at setup on 300 views per class; arg 0 columns, arg 1 rows of the
// foveal view, arg 2 foveal stereo (1) or the overview's depth (0).
void BM_PerceptionStep1DGlimpse(benchmark::State& bench) {
  const GraspScene& g = grasp();
  TrainingOptions options;
  options.pipeline.extractor = "glimpse_profile";
  const std::string fovea = fovealArgs(bench, options.pipeline);
  options.views = 300;
  std::string error;
  const std::shared_ptr<const PerceptionModel> classifier =
      bench::trainedOn(*g.model, options, error);
  if (!classifier) return bench.SkipWithError(error.c_str());
  perceptionStep(bench, *g.model, classifier);
  bench.SetLabel("two 128 px strips, glimpse_profile, " + fovea + ", mlp 40/60,30");
}
BENCHMARK(BM_PerceptionStep1DGlimpse)
    ->Args({16, 8, 1})
    ->Args({16, 8, 0})
    ->Args({16, 16, 1})
    ->Args({16, 16, 0})
    ->Unit(benchmark::kMicrosecond);

// The look of a tick where nothing needs attending (every region in view was classified
// recently): both strips, disparity and regions, no saccade.
void BM_OverviewStep1D(benchmark::State& bench) {
  const GraspScene& g = grasp();
  formats::Diagnostics d;
  const std::shared_ptr<const PerceptionModel> classifier =
      PerceptionModel::load(perceptionModelFile(*g.model, 0), d);
  if (!classifier) return bench.SkipWithError("no 1d model");
  const RetinaRenderer renderer(*g.model);
  const EyePoses eyes = eyePoses(*g.model, g.state, 0);
  std::size_t regions = 0;
  for (auto _ : bench) {
    Rng rng(7);
    const auto scene = renderer.scene(g.state, nearOf(g.state));
    const Look l = look(renderer, *scene, eyes, classifier->pipeline(), 6.0, 0.02, rng,
                        [](const std::vector<Region>&) { return -1; });
    regions += l.regions.size();
  }
  bench.counters["regions"] =
      benchmark::Counter(static_cast<double>(regions), benchmark::Counter::kAvgIterations);
  bench.SetLabel("two 128 px strips, no saccade");
}
BENCHMARK(BM_OverviewStep1D)->Unit(benchmark::kMicrosecond);

// The grasp world's model with its agent's retinas made 64x64 images (the shipped 2D model's).
Model with2D(const Model& of) {
  Model model = of;
  bench::asShipped2D(model.agents[0].perception);
  return model;
}

void BM_PerceptionStep2D(benchmark::State& bench) {
  const Model model = with2D(*grasp().model);
  formats::Diagnostics d;
  const std::shared_ptr<const PerceptionModel> classifier =
      PerceptionModel::load(perceptionModelFile(model, 0), d);
  if (!classifier) return bench.SkipWithError("no 2d model");
  perceptionStep(bench, model, classifier);
  bench.SetLabel("two 64x64 images, " + classifier->kind());
}
BENCHMARK(BM_PerceptionStep2D)->Unit(benchmark::kMicrosecond);

// One prediction of the shipped 1D model (features of the attended object).
void BM_Predict(benchmark::State& bench) {
  const GraspScene& g = grasp();
  formats::Diagnostics d;
  const std::shared_ptr<const PerceptionModel> classifier =
      PerceptionModel::load(perceptionModelFile(*g.model, 0), d);
  if (!classifier) return bench.SkipWithError("no 1d model");
  predictions(bench, g, classifier, classifier->kind());
}
BENCHMARK(BM_Predict)->Unit(benchmark::kMicrosecond);

// One prediction of the MLP somod train makes by default, a committee of a network of 40
// hidden units and one of 60 and 30, trained at setup on a few views of the grasp world's
// classes (its accuracy does not matter here, only its two forward passes).
void BM_PredictDefaultMlp(benchmark::State& bench) {
  const GraspScene& g = grasp();
  std::string error;
  const std::shared_ptr<const PerceptionModel> classifier = quickModel(g, {}, error);
  if (!classifier) return bench.SkipWithError(error.c_str());
  predictions(bench, g, classifier, classifier->kind() + " 40/60,30");
}
BENCHMARK(BM_PredictDefaultMlp)->Unit(benchmark::kMicrosecond);

// The features of the attended object's foveal view (the shipped model's extractor): the
// "features" stage of a look, apart from sensing (rendering, stereo, regions, saccade) and
// classifying (BM_Predict). Arg: 1 or 2 (dimensions of the retina).
void BM_Features(benchmark::State& bench) {
  const GraspScene& g = grasp();
  const Model model = bench.range(0) == 2 ? with2D(*g.model) : *g.model;
  formats::Diagnostics d;
  const std::shared_ptr<const PerceptionModel> classifier =
      PerceptionModel::load(perceptionModelFile(model, 0), d);
  if (!classifier) return bench.SkipWithError("no model");
  const RetinaPerceiver perceiver(model, classifier);
  Rng rng(7);
  const RetinaPerceiver::Glance glance = perceiver.glance(model, g.state, 0, rng, {});
  if (!glance.look.observation) return bench.SkipWithError("nothing in focus");
  const auto extractor = makeExtractor(classifier->pipeline().extractor);
  std::vector<float> out;
  for (auto _ : bench) {
    extractor->extract(glance.look.observation->region, glance.look.observation->fovea, out);
    benchmark::DoNotOptimize(out.data());
  }
  bench.SetLabel(classifier->pipeline().extractor + ", " + std::to_string(out.size()) +
                 " features, " + (bench.range(0) == 2 ? "64x64 images" : "128 px strips"));
}
BENCHMARK(BM_Features)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace somod::runtime

BENCHMARK_MAIN();
