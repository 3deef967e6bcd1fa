// Ticks per second of the whole runtime with 1 to 1,000 agents in one world, each working
// through the grasp mission on its own counter of primitives (bench_worlds.h): perceiving
// through the oracle (BM_Tick) and through their retinas with the shipped 1D model
// (BM_TickRetina), with the median and 99th percentile tick time and the share of each phase
// of a tick (near, sense, reason, act, objects: StepTimes; of sense, features and classify,
// summed over the threads).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "bench_worlds.h"
#include "somod/runtime/compile.h"
#include "somod/runtime/perceivers.h"
#include "somod/runtime/step.h"
#include "somod/runtime/training.h"

namespace {

using namespace somod;
using Clock = std::chrono::steady_clock;

// The q-quantile of sorted, non-empty values (the nearest rank at or below).
double quantile(const std::vector<double>& sorted, double q) {
  return sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(q * sorted.size()))];
}

void ticks(benchmark::State& bench, const std::string& perceiverName,
           const std::string& modelFile = "", double saccadeInterval = 0.0,
           int saccadesPerTick = 0) {
  const int agents = static_cast<int>(bench.range(0));
  const auto model =
      somod::bench::crowd(agents, perceiverName, modelFile, saccadeInterval, saccadesPerTick);
  formats::Diagnostics d;
  auto perceiver = runtime::makePerceivers(*model, perceiverName, d);
  if (!perceiver) return bench.SkipWithError("no perceiver");
  runtime::State warm = runtime::makeState(*model);
  for (int i = 0; i < 50; ++i) runtime::step(*model, warm, *perceiver);  // walking, searching
  runtime::State state = warm;
  runtime::StepTimes phases;
  std::vector<double> seconds;
  for (auto _ : bench) {
    const auto start = Clock::now();
    runtime::step(*model, state, *perceiver, &phases);
    seconds.push_back(std::chrono::duration<double>(Clock::now() - start).count());
    if (state.tick > 1500 || runtime::missionsEnded(state)) {
      bench.PauseTiming();
      state = warm;
      bench.ResumeTiming();
    }
  }
  std::sort(seconds.begin(), seconds.end());
  const double n = static_cast<double>(bench.iterations());
  bench.counters["agents"] = agents;
  bench.counters["ticks/s"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
  bench.counters["agent-ticks/s"] = benchmark::Counter(n * agents, benchmark::Counter::kIsRate);
  bench.counters["p50_ms"] = 1e3 * quantile(seconds, 0.50);
  bench.counters["p99_ms"] = 1e3 * quantile(seconds, 0.99);
  bench.counters["max_ms"] = 1e3 * seconds.back();
  bench.counters["near_ms"] = 1e3 * phases.near / n;
  bench.counters["sense_ms"] = 1e3 * phases.sense / n;
  bench.counters["features_ms"] = 1e3 * phases.features / n;  // summed over threads
  bench.counters["classify_ms"] = 1e3 * phases.classify / n;
  bench.counters["reason_ms"] = 1e3 * phases.reason / n;
  bench.counters["act_ms"] = 1e3 * phases.act / n;
  bench.counters["objects_ms"] = 1e3 * phases.objects / n;
  bench.SetLabel(perceiverName + ", " + std::to_string(agents) + " agents");
}

// Compiling the crowd's world (reading its objects, placing them, the reachability check of
// every place, position and start against the parts' footprints).
void BM_CompileCrowd(benchmark::State& bench) {
  const int agents = static_cast<int>(bench.range(0));
  for (auto _ : bench) benchmark::DoNotOptimize(somod::bench::crowd(agents, "oracle"));
  bench.counters["agents"] = agents;
}
BENCHMARK(BM_CompileCrowd)->Arg(100)->Arg(1000)->Arg(3000)->Unit(benchmark::kMillisecond);

void BM_Tick(benchmark::State& bench) {
  ticks(bench, "oracle");
}
BENCHMARK(BM_Tick)
    ->Arg(1)
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Enough ticks at each size for a 99th percentile that is not the worst tick: at least 300
// (the 99th percentile is then the third worst tick or better; 500 for 1,000 agents, the
// fifth worst), more where a tick is cheap. max_ms is the worst.
void BM_TickRetina(benchmark::State& bench) {
  ticks(bench, "retina");
}
BENCHMARK(BM_TickRetina)->Arg(1)->Iterations(2000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TickRetina)->Arg(10)->Iterations(1000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TickRetina)->Arg(30)->Iterations(500)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TickRetina)->Arg(100)->Iterations(300)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TickRetina)->Arg(300)->Iterations(300)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TickRetina)->Arg(1000)->Iterations(500)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same crowd whose agents wait arg 1 milliseconds (80: 4 ticks) after a look that recognised
// a region before their next saccade (perception.md, "Pacing"): against BM_TickRetina.
void BM_TickRetinaPaced(benchmark::State& bench) {
  const double interval = 1e-3 * static_cast<double>(bench.range(1));  // seconds
  ticks(bench, "retina", "", interval);
  bench.SetLabel("retina, saccade_interval " + std::to_string(bench.range(1)) + " ms");
}
BENCHMARK(BM_TickRetinaPaced)
    ->Args({1, 80})
    ->Iterations(2000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_TickRetinaPaced)
    ->Args({100, 80})
    ->Iterations(300)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_TickRetinaPaced)
    ->Args({1000, 80})
    ->Args({1000, 320})
    ->Iterations(500)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The same crowd sharing arg 1 saccades a tick between all its agents (the world's
// saccades_per_tick, perception.md "Pacing"): the worst ticks against BM_TickRetina's.
void BM_TickRetinaBudget(benchmark::State& bench) {
  ticks(bench, "retina", "", 0.0, static_cast<int>(bench.range(1)));
  bench.SetLabel("retina, saccades_per_tick " + std::to_string(bench.range(1)));
}
BENCHMARK(BM_TickRetinaBudget)
    ->Args({100, 10})
    ->Iterations(300)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_TickRetinaBudget)
    ->Args({1000, 100})
    ->Args({1000, 50})
    ->Args({1000, 25})
    ->Iterations(500)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The same crowd with the paper's 1D case: a model of strip_profile (no saccade; trained
// once, on 300 views of each of the crowd's primitives, into a temporary file; one network
// of 40 hidden units, as the figures of performance.md).
const std::string& stripModel() {
  static const std::string path = [] {
    runtime::TrainingOptions options;
    options.pipeline.extractor = "strip_profile";
    options.views = 300;
    options.classifierOptions.hidden = {40};
    std::string error;
    const auto trained = somod::bench::trainedOn(*somod::bench::crowd(1, "oracle"), options, error);
    if (!trained) return std::string();
    const std::string file =
        (std::filesystem::temp_directory_path() / "somod-bench-strips.yml").string();
    return trained->save(file).hasErrors() ? std::string() : file;
  }();
  return path;
}

void BM_TickRetinaStrips(benchmark::State& bench) {
  if (stripModel().empty()) return bench.SkipWithError("could not train a strip_profile model");
  ticks(bench, "retina", stripModel());
  bench.SetLabel("strip_profile, no saccade");
}
BENCHMARK(BM_TickRetinaStrips)
    ->Arg(1)
    ->Iterations(2000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_TickRetinaStrips)
    ->Arg(100)
    ->Iterations(300)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_TickRetinaStrips)
    ->Arg(1000)
    ->Iterations(500)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The paper's grasp world (samples/worlds/grasp.world.json) with its one agent perceiving
// through its retinas (the shipped model), run mission after mission, each from the start
// with the next seed: one iteration is one tick. What the figures are of is one agent's
// perception step in a run (the overview every tick, a saccade and classification on the
// ticks that need one), against the single looks of perception_bench. sense_us is the mean
// perception time of a tick (sensing, features, classification: StepTimes::sense), p50/p99
// of it over the ticks; looks_per_tick the share of ticks that classified a look.
void BM_TickGraspWorld(benchmark::State& bench) {
  runtime::CompileResult compiled =
      runtime::compileWorldFile(std::string(SOMOD_SAMPLES_DIR) + "/worlds/grasp.world.json");
  if (!compiled.ok()) return bench.SkipWithError("the grasp world does not compile");
  const runtime::Model& model = *compiled.model;
  formats::Diagnostics d;
  auto perceiver = runtime::makePerceivers(model, "retina", d);
  if (!perceiver) return bench.SkipWithError("no retina perceiver");
  std::uint64_t seed = 1;
  runtime::State state = runtime::makeState(model, seed);
  std::vector<double> sense;
  int looks = 0, missions = 0, completed = 0;
  for (auto _ : bench) {
    runtime::StepTimes phases;
    runtime::step(model, state, *perceiver, &phases);
    sense.push_back(phases.sense);
    looks += phases.classify > 0 ? 1 : 0;
    if (runtime::missionsEnded(state) || state.tick > 5000) {
      bench.PauseTiming();
      ++missions;
      completed +=
          state.agents[0].mission.status == runtime::MissionState::Status::Completed ? 1 : 0;
      state = runtime::makeState(model, ++seed);
      bench.ResumeTiming();
    }
  }
  std::sort(sense.begin(), sense.end());
  double total = 0;
  for (double s : sense) total += s;
  const auto n = static_cast<double>(sense.size());
  bench.counters["sense_us"] = 1e6 * total / n;
  bench.counters["sense_p50_us"] = 1e6 * quantile(sense, 0.50);
  bench.counters["sense_p99_us"] = 1e6 * quantile(sense, 0.99);
  bench.counters["looks_per_tick"] = looks / n;
  bench.counters["missions"] = missions;
  bench.counters["completed"] = completed;
  bench.SetLabel("grasp world, 1 agent, retina (shipped model), tick = 0.02 s");
}
BENCHMARK(BM_TickGraspWorld)->Iterations(20000)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
