// Real perception in whole runs: every sample world's missions complete when its agents
// see with their retinas, runs are reproducible, and a model that does not fit the world
// is refused with the world file and the agent's perception pointer.
#include <gtest/gtest.h>

#include "run_util.h"
#include "somod/runtime/classifier.h"
#include "somod/runtime/perceivers.h"

namespace somod::runtime {
namespace {

class EverySampleWorld : public ::testing::TestWithParam<std::string> {};

TEST_P(EverySampleWorld, CompletesEveryMissionSeeingWithRetinas) {
  const test::WorldRun run =
      test::runWorld("worlds/" + GetParam() + ".world.json", 0, 20000, {}, "");
  ASSERT_TRUE(run.model);
  for (const AgentModel& a : run.model->agents) EXPECT_EQ(a.perception.perceiver, "retina");
  for (std::size_t a = 0; a < run.state.agents.size(); ++a)
    EXPECT_EQ(run.state.agents[a].mission.status, MissionState::Status::Completed)
        << run.model->agents[a].name << "\n"
        << run.eventLog();
  EXPECT_TRUE(run.hasEvent("object-found")) << run.eventLog();
}

INSTANTIATE_TEST_SUITE_P(Perception, EverySampleWorld,
                         ::testing::Values("grasp", "door", "chair", "printer", "lift", "preempt"));

TEST(RetinaRuns, FindEachPrimitiveAsAWholeObjectOfItsClass) {
  const test::WorldRun run = test::runWorld("worlds/grasp.world.json", 0, 20000, {}, "retina");
  for (const std::string name : {"cone", "cylinder", "sphere"})
    EXPECT_TRUE(run.hasEvent("object-found", "found " + name + " (" + name + ")"))
        << run.eventLog();
  EXPECT_FALSE(run.hasEvent("object-found", ", part,")) << run.eventLog();
}

TEST(RetinaRuns, ASeedGivesTheSameTraceByteForByte) {
  const test::WorldRun first = test::runWorld("worlds/grasp.world.json", 5, 3000, {}, "retina");
  const test::WorldRun second = test::runWorld("worlds/grasp.world.json", 5, 3000, {}, "retina");
  ASSERT_FALSE(first.trace.empty());
  EXPECT_EQ(first.trace, second.trace);
}

std::shared_ptr<const Model> compiled(const std::string& world) {
  const CompileResult r = compileWorldFile(std::string(SOMOD_SAMPLES_DIR) + "/worlds/" + world);
  EXPECT_TRUE(r.ok());
  return r.model;
}

TEST(RetinaModels, AModelForAnotherRetinaIsRefused) {
  std::shared_ptr<const Model> model = compiled("grasp.world.json");
  ASSERT_TRUE(model);
  Model changed = *model;
  changed.agents[0].perception.width = 64;  // the shipped model is for 128 px strips
  formats::Diagnostics d;
  EXPECT_EQ(makePerceivers(changed, "retina", d), nullptr);
  ASSERT_TRUE(d.hasErrors());
  const formats::Diagnostic& e = d.items()[0];
  EXPECT_EQ(e.file, model->file);
  EXPECT_EQ(e.pointer, "/agents/0/perception/retina");
  EXPECT_NE(e.message.find("1d 64 x 1 px"), std::string::npos) << e.message;
  EXPECT_NE(e.message.find("1d 128 px"), std::string::npos) << e.message;
}

TEST(RetinaModels, AMissingModelFileIsNamed) {
  std::shared_ptr<const Model> model = compiled("grasp.world.json");
  ASSERT_TRUE(model);
  Model changed = *model;
  changed.agents[0].perception.model = "no-such-model.yml";
  formats::Diagnostics d;
  EXPECT_EQ(makePerceivers(changed, "", d), nullptr);
  ASSERT_TRUE(d.hasErrors());
  EXPECT_NE(formats::formatDiagnostic(d.items()[0]).find("no-such-model.yml"), std::string::npos);
  EXPECT_NE(formats::formatDiagnostic(d.items()[0]).find("does not exist"), std::string::npos);
}

TEST(RetinaModels, AModelThatKnowsNoneOfTheWorldsClassesIsRefused) {
  std::shared_ptr<const Model> model = compiled("grasp.world.json");
  ASSERT_TRUE(model);
  formats::Diagnostics loading;
  const auto classifier = PerceptionModel::load(perceptionModelFile(*model, 0), loading);
  ASSERT_TRUE(classifier);
  Model changed = *model;
  changed.classes = {"anvil"};
  for (ObjectModel& om : changed.objects) om.classIndex = om.perceptible ? 0 : -1;
  const formats::Diagnostics d = checkPerceptionModel(changed, 0, *classifier, "m.yml");
  ASSERT_TRUE(d.hasErrors());
  EXPECT_EQ(d.items()[0].pointer, "/agents/0/perception/model");
  EXPECT_NE(d.items()[0].message.find("knows none of the world's classes"), std::string::npos);
}

TEST(RetinaModels, AnUnknownPerceiverIsNamed) {
  std::shared_ptr<const Model> model = compiled("grasp.world.json");
  ASSERT_TRUE(model);
  formats::Diagnostics d;
  EXPECT_EQ(makePerceivers(*model, "sonar", d), nullptr);
  ASSERT_TRUE(d.hasErrors());
  EXPECT_NE(d.items()[0].message.find("unknown perceiver 'sonar'"), std::string::npos);
}

}  // namespace
}  // namespace somod::runtime
