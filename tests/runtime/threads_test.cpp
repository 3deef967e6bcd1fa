// Perception spread over threads: a world with six retina agents (enough for the step to
// perceive in parallel) gives the same trace byte for byte on one thread and on two. This is
// also the multi-threaded perception the ThreadSanitizer build checks.
#include <gtest/gtest.h>
#include <omp.h>

#include <sstream>

#include "somod/formats/io.h"
#include "somod/runtime/compile.h"
#include "somod/runtime/output.h"
#include "somod/runtime/perceivers.h"
#include "somod/runtime/step.h"

namespace somod::test {
namespace {

/// The grasp world with five more agents beside the first, each with the same mission.
std::shared_ptr<const runtime::Model> crowdedGrasp() {
  const std::string file = std::string(SOMOD_SAMPLES_DIR) + "/worlds/grasp.world.json";
  formats::WorldRead read = formats::readWorldFile(file);
  EXPECT_TRUE(read.ok());
  if (!read.ok()) return nullptr;
  formats::WorldSpec world = *read.world;
  const formats::AgentSpec first = world.agents.front();
  for (int k = 1; k <= 5; ++k) {
    formats::AgentSpec a = first;
    a.name = first.name + "_" + std::to_string(k);
    a.pose.translation.y() += 0.6 * (k % 2 == 0 ? k / 2 : -(k + 1) / 2);  // metres
    a.pose.translation.x() -= 0.5 * k;
    world.agents.push_back(a);
  }
  runtime::CompileResult compiled = runtime::compileWorld(world);
  std::string problems;
  for (const formats::Diagnostic& d : compiled.diagnostics.items())
    problems += formats::formatDiagnostic(d) + "\n";
  EXPECT_TRUE(compiled.ok()) << problems;
  return compiled.model;
}

std::string traceOn(const runtime::Model& model, int threads, std::int64_t ticks) {
  omp_set_num_threads(threads);
  runtime::State state = runtime::makeState(model, 5);
  formats::Diagnostics unusable;
  const std::unique_ptr<runtime::Perceiver> perceiver =
      runtime::makePerceivers(model, "retina", unusable);
  EXPECT_TRUE(perceiver != nullptr && perceiver->costly());
  if (!perceiver) return {};
  std::ostringstream trace;
  runtime::TraceWriter writer(trace);
  while (state.tick < ticks && !runtime::missionsEnded(state)) {
    runtime::step(model, state, *perceiver);
    writer.write(model, state);
  }
  return trace.str();
}

TEST(Threads, SixRetinaAgentsGiveTheSameTraceOnOneAndTwoThreads) {
  const std::shared_ptr<const runtime::Model> model = crowdedGrasp();
  ASSERT_TRUE(model);
  ASSERT_EQ(model->agents.size(), 6u);
  const std::string one = traceOn(*model, 1, 300);
  const std::string two = traceOn(*model, 2, 300);
  omp_set_num_threads(omp_get_num_procs());
  ASSERT_GT(one.size(), 1000u);
  EXPECT_TRUE(one == two) << "the traces differ (" << one.size() << " and " << two.size()
                          << " bytes)";
}

// The same with one saccade a tick shared by the six (the world's saccades_per_tick): who
// gets one is decided between two parallel loops, and must not depend on the threads.
TEST(Threads, ABudgetOfSaccadesGivesTheSameTraceOnOneAndTwoThreads) {
  const std::shared_ptr<const runtime::Model> crowded = crowdedGrasp();
  ASSERT_TRUE(crowded);
  runtime::Model model = *crowded;
  model.saccadesPerTick = 1;
  const std::string one = traceOn(model, 1, 600);
  const std::string two = traceOn(model, 2, 600);
  const std::string unbudgeted = traceOn(*crowded, 2, 600);
  omp_set_num_threads(omp_get_num_procs());
  ASSERT_GT(one.size(), 1000u);
  EXPECT_TRUE(one == two) << "the traces differ (" << one.size() << " and " << two.size()
                          << " bytes)";
  EXPECT_FALSE(one == unbudgeted) << "six agents want more than one saccade on some tick";
}

}  // namespace
}  // namespace somod::test
