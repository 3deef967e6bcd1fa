// Loading and validating object files against a raw nlohmann_json parse of the same bytes:
// the cost of positions, typed reading and semantic checks over plain JSON parsing.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "somod/formats/behaviour_text.h"
#include "somod/formats/io.h"
#include "somod/formats/validator.h"

namespace {

using namespace somod::formats;

std::string sample(const char* name) {
  std::ifstream in(std::string(SOMOD_SAMPLES_DIR) + "/objects/" + name + ".smobj");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const PostureLibrary& postures() {
  static PostureLibrary lib = [] {
    PostureLibrary l;
    l.load(std::string(SOMOD_RESOURCE_DIR) + "/gestures/postures.json");
    return l;
  }();
  return lib;
}

const char* const kNames[] = {"cone", "door", "printer"};

void BM_RawJsonParse(benchmark::State& state) {
  const std::string text = sample(kNames[state.range(0)]);
  for (auto _ : state) {
    Json j = Json::parse(text);
    benchmark::DoNotOptimize(j);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
  state.SetLabel(kNames[state.range(0)]);
}
BENCHMARK(BM_RawJsonParse)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

void BM_ReadObject(benchmark::State& state) {
  const std::string text = sample(kNames[state.range(0)]);
  for (auto _ : state) {
    ObjectRead r = readObjectText(text, "x.smobj");
    benchmark::DoNotOptimize(r);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
  state.SetLabel(kNames[state.range(0)]);
}
BENCHMARK(BM_ReadObject)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

void BM_ReadAndValidateObject(benchmark::State& state) {
  const std::string text = sample(kNames[state.range(0)]);
  ValidateOptions options;
  options.checkFiles = false;
  options.postures = &postures();
  for (auto _ : state) {
    ObjectRead r = readObjectText(text, "x.smobj");
    Diagnostics d = validateObject(*r.object, options);
    benchmark::DoNotOptimize(d);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));  // files validated
  state.SetLabel(kNames[state.range(0)]);
}
BENCHMARK(BM_ReadAndValidateObject)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

void BM_WriteObject(benchmark::State& state) {
  const ObjectRead r = readObjectText(sample(kNames[state.range(0)]));
  for (auto _ : state) benchmark::DoNotOptimize(writeObject(*r.object));
  state.SetLabel(kNames[state.range(0)]);
}
BENCHMARK(BM_WriteObject)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

void BM_ParseBehaviourText(benchmark::State& state) {
  const ObjectRead r = readObjectText(sample("printer"));
  std::string text;
  for (const Behaviour& b : r.object->behaviours) text += printBehaviour(b);
  for (auto _ : state) benchmark::DoNotOptimize(parseBehaviours(text));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_ParseBehaviourText)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
