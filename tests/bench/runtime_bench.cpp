// Ticks per second of the runtime with 1, 10, 100 and 1,000 agents perceiving through the
// oracle, each working through the grasp mission on its own counter of primitives (four
// objects per agent, laid out on a grid 4 m apart).
#include <benchmark/benchmark.h>

#include <cmath>

#include "somod/runtime/compile.h"
#include "somod/runtime/step.h"

namespace {

using namespace somod;

std::shared_ptr<const runtime::Model> crowd(int agents) {
  formats::WorldSpec w;
  w.source.path =
      std::string(SOMOD_SAMPLES_DIR) + "/worlds/bench.world.json";  // anchors relative paths
  w.name = "bench";
  const int side = static_cast<int>(std::ceil(std::sqrt(agents)));
  for (int i = 0; i < agents; ++i) {
    const double x = 4.0 * (i % side), y = 4.0 * (i / side);
    auto place = [&](const std::string& name, const std::string& file, double dx, double dy,
                     double z) {
      formats::ObjectInstance o;
      o.name = name + std::to_string(i);
      o.file = "../objects/" + file + ".smobj";
      o.pose.translation = formats::Vec3(x + dx, y + dy, z);
      w.objects.push_back(o);
    };
    place("counter", "counter", 1.5, 0, 0);
    place("cone", "cone", 1.25, -0.5, 1.0);
    place("cylinder", "cylinder", 1.25, 0, 1.0);
    place("sphere", "sphere", 1.25, 0.5, 1.0);
    formats::AgentSpec a;
    a.name = "agent" + std::to_string(i);
    a.body = "humanoid";
    a.pose.translation = formats::Vec3(x - 1.0, y, 0);
    a.perception.perceiver = "oracle";
    a.perception.range = 3.0;
    a.mission = "../missions/grasp.mission";
    w.agents.push_back(a);
  }
  w.places.push_back({"start", formats::Vec3(-1, 0, 0), 0.0, formats::Json::object()});
  runtime::CompileResult r = runtime::compileWorld(w);
  if (!r.ok()) throw std::runtime_error(formats::formatDiagnostic(r.diagnostics.items()[0]));
  return r.model;
}

void BM_Tick(benchmark::State& bench) {
  const int agents = static_cast<int>(bench.range(0));
  const auto model = crowd(agents);
  runtime::OraclePerceiver oracle;
  runtime::State warm = runtime::makeState(*model);
  for (int i = 0; i < 50; ++i) runtime::step(*model, warm, oracle);  // walking, searching, reaching
  runtime::State state = warm;
  for (auto _ : bench) {
    runtime::step(*model, state, oracle);
    if (state.tick > 1500 || runtime::missionsEnded(state)) {
      bench.PauseTiming();
      state = warm;
      bench.ResumeTiming();
    }
  }
  bench.counters["agents"] = agents;
  bench.counters["ticks/s"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
  bench.counters["agent-ticks/s"] = benchmark::Counter(
      static_cast<double>(bench.iterations()) * agents, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Tick)
    ->Arg(1)
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
