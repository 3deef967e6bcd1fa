// Classifiers on the five primitives' features (1D strips of 128 px, noise 0.02, views
// rendered once): training time and the held-out accuracy it reaches, for MLP trained by
// back-propagation (the paper's BPNN) and by RPROP, the SOM and kNN; predictions per second
// one at a time and in batches of 256, on 1 and 2 threads; features per retina; the
// training time each needs to reach a target accuracy.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <iterator>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

#include "somod/formats/io.h"
#include "somod/runtime/classifier.h"
#include "somod/runtime/compile.h"
#include "somod/runtime/features.h"
#include "somod/runtime/training.h"

namespace somod::runtime {
namespace {

constexpr int kBatch = 256;

// The MLP kinds are one network of 40 hidden units, but for mlp-default: the committee
// somod train makes by default (a network of 40 and one of 60 and 30).
struct Kind {
  const char* name;
  const char* classifier;
  bool rprop;
  bool committee = false;
};
const Kind kKinds[] = {{"mlp-backprop", "mlp", false},
                       {"mlp-rprop", "mlp", true},
                       {"som", "som", false},
                       {"knn", "knn", false},
                       {"mlp-default", "mlp", false, true}};
constexpr int kKindCount = static_cast<int>(std::size(kKinds));

// The five primitives, their training views (200 per class) and held-out views (50 per
// class, another seed: viewpoints training never saw).
struct Views {
  std::vector<ObjectModel> objects;
  TrainingOptions options;
  std::vector<std::string> classes;
  std::vector<TrainingView> train, test;
  std::vector<float> samples;
  std::vector<int> labels;
  int features = 0;
  Views() {
    MeshCache meshes;
    for (const char* n : {"cone", "cylinder", "sphere", "box", "prism"}) {
      formats::ObjectRead read =
          formats::readObjectFile(std::string(SOMOD_SAMPLES_DIR) + "/objects/" + n + ".smobj");
      formats::Diagnostics d;
      auto compiled = compileObject(
          std::make_shared<const formats::SmartObject>(std::move(*read.object)), {}, meshes, d);
      if (!compiled) throw std::runtime_error(std::string(n) + " does not compile");
      objects.push_back(std::move(*compiled));
    }
    classes = perceptibleClasses(objects);
    train = renderViews(objects, options, 200, 1);
    test = renderViews(objects, options, 50, 2);
    for (const TrainingView& v : train) {
      samples.insert(samples.end(), v.features.begin(), v.features.end());
      labels.push_back(v.label);
    }
    features = static_cast<int>(train.front().features.size());
  }
  std::unique_ptr<PerceptionModel> fit(const Kind& kind, int iterations) const {
    ClassifierOptions o;
    o.rprop = kind.rprop;
    if (!kind.committee) o.hidden = {40};
    if (iterations > 0) o.iterations = iterations;
    std::string error;
    auto m = PerceptionModel::train(kind.classifier, classes, options.pipeline, samples, features,
                                    labels, o, error);
    if (!m) throw std::runtime_error(error);
    return m;
  }
};

const Views& views() {
  static const Views v;
  return v;
}

// Args: kind, epochs (MLP and SOM; 0 for the default, 2000 for the MLP).
void BM_Train(benchmark::State& bench) {
  const Views& v = views();
  const Kind& kind = kKinds[bench.range(0)];
  std::unique_ptr<PerceptionModel> model;
  for (auto _ : bench) model = v.fit(kind, static_cast<int>(bench.range(1)));
  bench.counters["accuracy"] = evaluate(*model, v.classes, v.test).accuracy;
  bench.counters["train_views"] = static_cast<double>(v.train.size());
  bench.SetLabel(std::string(kind.name) + ", " + std::to_string(v.features) + " features");
}
BENCHMARK(BM_Train)
    ->ArgsProduct({{0, 1}, {100, 300, 1000, 2000}})
    ->ArgsProduct({{2}, {0}})
    ->ArgsProduct({{3}, {0}})
    ->ArgsProduct({{4}, {0}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Time to a target accuracy: epochs doubled from 10 (MLP, SOM; kNN has no epochs and is
// trained once) until the held-out accuracy reaches the target; the time is the sum of
// every training on the way, as for someone searching the budget. Args: kind, target (%).
void BM_TimeToTarget(benchmark::State& bench) {
  const Views& v = views();
  const Kind& kind = kKinds[bench.range(0)];
  const double target = static_cast<double>(bench.range(1)) / 100.0;
  const bool epochs = std::string(kind.classifier) != "knn";
  double seconds = 0.0, best = 0.0;
  int reached = 0;
  for (auto _ : bench) {
    seconds = best = 0.0;
    reached = 0;
    for (int n = 10; n <= 2560; n *= 2) {
      const auto start = std::chrono::steady_clock::now();
      const std::unique_ptr<PerceptionModel> model = v.fit(kind, epochs ? n : 0);
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      best = std::max(best, evaluate(*model, v.classes, v.test).accuracy);
      if (best >= target) {
        reached = epochs ? n : 1;
        break;
      }
      if (!epochs) break;
    }
  }
  bench.counters["target"] = target;
  bench.counters["reached"] = reached > 0 ? 1.0 : 0.0;
  bench.counters["epochs"] = reached;
  bench.counters["seconds_to_target"] = reached > 0 ? seconds : 0.0;
  bench.counters["best_accuracy"] = best;
  bench.SetLabel(std::string(kind.name) + (reached > 0 ? ", reached" : ", not reached"));
}
BENCHMARK(BM_TimeToTarget)
    ->ArgsProduct({{0, 1, 2, 3}, {70, 90}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

const PerceptionModel& trained(int kind) {
  static std::unique_ptr<PerceptionModel> models[kKindCount];
  static std::once_flag once[kKindCount];
  std::call_once(once[kind], [&] { models[kind] = views().fit(kKinds[kind], 0); });
  return *models[kind];
}

// One prediction at a time; arg: kind. Threads share one model (predict is const).
void BM_Predict(benchmark::State& bench) {
  const Views& v = views();
  const PerceptionModel& model = trained(static_cast<int>(bench.range(0)));
  std::size_t k = static_cast<std::size_t>(bench.thread_index()) * 7;
  for (auto _ : bench)
    benchmark::DoNotOptimize(model.predict(v.test[k++ % v.test.size()].features).label);
  bench.SetItemsProcessed(static_cast<std::int64_t>(bench.iterations()));
  bench.SetLabel(kKinds[bench.range(0)].name);
}
BENCHMARK(BM_Predict)->DenseRange(0, kKindCount - 1)->Threads(1)->Threads(2)->UseRealTime();

// Batches of 256 in one call; arg: kind.
void BM_PredictBatch(benchmark::State& bench) {
  const Views& v = views();
  const PerceptionModel& model = trained(static_cast<int>(bench.range(0)));
  std::vector<float> rows;
  for (int i = 0; i < kBatch; ++i) {
    const auto& f = v.test[static_cast<std::size_t>(i) % v.test.size()].features;
    rows.insert(rows.end(), f.begin(), f.end());
  }
  for (auto _ : bench) benchmark::DoNotOptimize(model.predictBatch(rows, kBatch));
  bench.SetItemsProcessed(static_cast<std::int64_t>(bench.iterations()) * kBatch);
  bench.SetLabel(std::string(kKinds[bench.range(0)].name) + ", batches of 256");
}
BENCHMARK(BM_PredictBatch)->DenseRange(0, kKindCount - 1)->Threads(1)->Threads(2)->UseRealTime();

}  // namespace
}  // namespace somod::runtime

BENCHMARK_MAIN();
