// The mission language: parsing, printing, and the diagnostics of bad missions.
#include <gtest/gtest.h>

#include "somod/formats/mission.h"

namespace somod::formats {
namespace {

const char* kMission =
    "# grasp the primitives in turn\n"
    "mission grasp_primitives\n"
    "\n"
    "# the cone first\n"
    "task cone priority 2 on_preempt abandon  # most wanted\n"
    "  find cone tag graspable within 6.0 timeout 30.0\n"
    "  use grasp timeout 20.0\n"
    "  wait 1.0\n"
    "  use release\n"
    "end\n"
    "\n"
    "task home\n"
    "  # back to the start\n"
    "  goto start\n"
    "  goto 1.5 -2.0 heading 3.14 timeout 10.0\n"
    "end\n"
    "\n"
    "# done\n";

TEST(Mission, ParsesEveryStepKind) {
  MissionParse p = parseMission(kMission, "m.mission");
  ASSERT_TRUE(p.ok()) << formatDiagnostic(p.diagnostics.items()[0]);
  const Mission& m = p.mission;
  EXPECT_EQ(m.name, "grasp_primitives");
  ASSERT_EQ(m.tasks.size(), 2u);
  const MissionTask& cone = m.tasks[0];
  EXPECT_EQ(cone.priority, 2);
  EXPECT_EQ(cone.onPreempt, PreemptPolicy::Abandon);
  EXPECT_EQ(cone.comment, "most wanted");
  ASSERT_EQ(cone.comments.size(), 1u);
  ASSERT_EQ(cone.steps.size(), 4u);
  EXPECT_EQ(cone.steps[0].kind, MissionStep::Kind::Find);
  EXPECT_EQ(cone.steps[0].className, "cone");
  EXPECT_EQ(cone.steps[0].tag, "graspable");
  EXPECT_DOUBLE_EQ(*cone.steps[0].within, 6.0);
  EXPECT_DOUBLE_EQ(*cone.steps[0].timeout, 30.0);
  EXPECT_EQ(cone.steps[1].behaviour, "grasp");
  const MissionTask& home = m.tasks[1];
  EXPECT_EQ(home.priority, 0);
  EXPECT_EQ(home.steps[1].place, "start");
  ASSERT_TRUE(home.steps[2].point.has_value());
  EXPECT_DOUBLE_EQ(home.steps[2].point->y(), -2.0);
  EXPECT_DOUBLE_EQ(*home.steps[2].heading, 3.14);
  EXPECT_EQ(m.trailingComments, std::vector<std::string>{"done"});
}

TEST(Mission, PrintsBackExactly) {
  MissionParse p = parseMission(kMission);
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(printMission(p.mission), kMission);
}

TEST(Mission, RepeatCountsAndForeverParseAndPrint) {
  const char* text =
      "mission patrol\n\ntask round repeat forever\n  goto a\nend\n\ntask thrice priority 1 "
      "repeat 3\n  wait 1.0\nend\n\ntask once\n  wait 1.0\nend\n";
  MissionParse p = parseMission(text);
  ASSERT_TRUE(p.ok()) << formatDiagnostic(p.diagnostics.items()[0]);
  ASSERT_EQ(p.mission.tasks.size(), 3u);
  EXPECT_EQ(p.mission.tasks[0].repeat, kRepeatForever);
  EXPECT_EQ(p.mission.tasks[1].repeat, 3);
  EXPECT_EQ(p.mission.tasks[2].repeat, 1);
  EXPECT_EQ(printMission(p.mission), text);
}

TEST(Mission, BadMissionsGetPositions) {
  struct Case {
    const char* text;
    int line, column;
    const char* message;
  } cases[] = {
      {"task a\nend\n", 1, 1, "a mission file starts with 'mission NAME', found 'task'"},
      {"mission m\ntask a\n  fnd cone\nend\n", 3, 3, "unknown step 'fnd'"},
      {"mission m\ntask a priority high\nend\n", 2, 17,
       "expected an integer priority, found 'high'"},
      {"mission m\ntask a\n  find cone within\nend\n", 3, 19,
       "expected a radius in metres, found the end of the line"},
      {"mission m\ntask a\n  goto 1.0\nend\n", 3, 11,
       "expected y in metres, found the end of the line"},
      {"mission m\ntask a\n  wait 1\n", 4, 1, "missing 'end' of task 'a' begun at line 2"},
      {"mission m\n", 2, 1, "mission 'm' has no tasks"},
      {"mission m\ntask a repeat\nend\n", 2, 14,
       "expected a count or 'forever' after 'repeat', found the end of the line"},
      {"mission m\ntask a repeat 0\nend\n", 2, 15,
       "a task repeats 1 to 1000000 times (or 'forever')"},
      {"mission m\ntask a repeat always\nend\n", 2, 15,
       "expected a count or 'forever' after 'repeat', found 'always'"},
  };
  for (const Case& c : cases) {
    MissionParse p = parseMission(c.text, "x.mission");
    ASSERT_FALSE(p.ok()) << c.text;
    const Diagnostic& d = p.diagnostics.items()[0];
    EXPECT_EQ(d.line, c.line) << c.text;
    EXPECT_EQ(d.column, c.column) << c.text;
    EXPECT_EQ(d.message, c.message) << c.text;
  }
  MissionParse typo = parseMission("mission m\ntask a\n  fnd cone\nend\n");
  EXPECT_EQ(typo.diagnostics.items()[0].suggestion, "did you mean 'find'?");
}

TEST(Mission, MissingFileIsADiagnostic) {
  MissionParse p = readMissionFile("/nonexistent/x.mission");
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.diagnostics.items()[0].code, "unreadable");
}

}  // namespace
}  // namespace somod::formats
