// World files: reading, defaults, unknown members, canonical writing.
#include <gtest/gtest.h>

#include "somod/formats/io.h"

namespace somod::formats {
namespace {

const char* kWorld = R"({
  "format": "somod-world", "version": 1, "name": "w", "time_step": 0.05, "seed": 7,
  "lights": [{"position": [0, 0, 3]}],
  "places": [{"name": "start", "position": [1, 2, 0], "heading": 1.5}],
  "objects": [{"name": "door1", "file": "../objects/door.smobj",
               "pose": {"translation": [3, 0, 0], "rpy": [0, 0, 1.57]},
               "variables": {"locked": true, "state": "open"}}],
  "agents": [{"name": "ana", "body": {"preset": "humanoid", "speed": 1.2},
              "perception": {"retina": "2d", "width": 64, "noise": 0.01},
              "mission": "../missions/door.mission", "x-note": "kept"}],
  "x-editor": {"zoom": 2}
})";

TEST(World, ReadsEveryMember) {
  WorldRead r = readWorldText(kWorld, "w.world.json");
  ASSERT_TRUE(r.ok()) << formatDiagnostic(r.diagnostics.items()[0]);
  const WorldSpec& w = *r.world;
  EXPECT_EQ(w.seed, 7u);
  EXPECT_DOUBLE_EQ(w.timeStep, 0.05);
  ASSERT_EQ(w.objects.size(), 1u);
  ASSERT_EQ(w.objects[0].variables.size(), 2u);
  EXPECT_EQ(w.objects[0].variables[0].first, "locked");
  EXPECT_EQ(w.agents[0].perception.height, 64) << "a 2D retina is square by default";
  EXPECT_EQ(w.agents[0].body["speed"], 1.2);
  EXPECT_EQ(w.agents[0].extra["x-note"], "kept");
  EXPECT_EQ(w.extra["x-editor"]["zoom"], 2);
  EXPECT_TRUE(r.diagnostics.empty());
}

TEST(World, WritesCanonicallyAndStably) {
  WorldRead r = readWorldText(kWorld);
  ASSERT_TRUE(r.ok());
  const std::string once = writeWorld(*r.world);
  WorldRead again = readWorldText(once);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(*again.world, *r.world);
  EXPECT_EQ(writeWorld(*again.world), once);
}

TEST(World, PerceptionPacingIsReadAndWrittenOnlyWhenSet) {
  WorldRead r = readWorldText(kWorld);
  ASSERT_TRUE(r.ok());
  const PerceptionSettings defaults;
  EXPECT_EQ(r.world->agents[0].perception.memory, 2.5);
  EXPECT_EQ(r.world->agents[0].perception.refresh, 1.0);
  EXPECT_EQ(r.world->agents[0].perception.saccadeInterval, 0.0);
  const std::string plain = writeWorld(*r.world);
  EXPECT_EQ(plain.find("saccade_interval"), std::string::npos)
      << "files without it stay as they were";
  EXPECT_EQ(plain.find("\"memory\""), std::string::npos);
  WorldSpec paced = *r.world;
  paced.agents[0].perception.memory = 6.0;
  paced.agents[0].perception.refresh = 2.0;
  paced.agents[0].perception.saccadeInterval = 0.08;
  paced.saccadesPerTick = 40;
  EXPECT_EQ(plain.find("saccades_per_tick"), std::string::npos);
  const std::string text = writeWorld(paced);
  EXPECT_NE(text.find("\"saccade_interval\": 0.08"), std::string::npos) << text;
  EXPECT_NE(text.find("\"saccades_per_tick\": 40"), std::string::npos) << text;
  WorldRead again = readWorldText(text);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(*again.world, paced);
  EXPECT_FALSE(*again.world == *r.world);
}

TEST(World, BadMembersAreDiagnosed) {
  WorldRead r = readWorldText(R"({"format": "somod-world", "version": 1, "seed": -3,
    "agents": [{"name": "a", "body": 3}], "objects": [{"file": "x.smobj"}]})",
                              "bad.world.json");
  ASSERT_FALSE(r.ok());
  std::vector<std::string> pointers;
  for (const Diagnostic& d : r.diagnostics.items()) pointers.push_back(d.pointer);
  EXPECT_EQ(pointers, (std::vector<std::string>{"/seed", "/objects/0", "/agents/0/body"}));
}

}  // namespace
}  // namespace somod::formats
