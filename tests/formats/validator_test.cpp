// The validator on objects built in code: one rule per test, each fed a minimal breach.
#include <gtest/gtest.h>

#include "somod/formats/behaviour_text.h"
#include "somod/formats/validator.h"

namespace somod::formats {
namespace {

SmartObject base() {
  SmartObject o;
  o.description.name = "Thing";
  o.description.className = "thing";
  Part body;
  body.name = "body";
  body.geometry.primitive = PrimitiveKind::Sphere;
  body.mass = 1.0;
  o.parts.push_back(body);
  Position front;
  front.name = "front";
  o.positions.push_back(front);
  Gesture grasp;
  grasp.name = "grasp";
  grasp.part = "body";
  grasp.posture.joints.assign(kPostureJoints, 0.0);
  o.gestures.push_back(grasp);
  Variable state;
  state.name = "state";
  state.type = VarType::Enum;
  state.values = {"off", "on"};
  state.initial = std::string("off");
  o.variables.push_back(state);
  Variable level;
  level.name = "level";
  level.type = VarType::Int;
  level.min = 0;
  level.max = 3;
  level.initial = std::int64_t{0};
  o.variables.push_back(level);
  Action spin;
  spin.name = "spin";
  spin.part = "body";
  spin.max = 1.0;
  o.actions.push_back(spin);
  Command turn;
  turn.name = "turn";
  turn.moves.push_back({"spin", 1.0, "", std::nullopt, Json::object()});
  o.commands.push_back(turn);
  return o;
}

Behaviour behaviour(const std::string& text) {
  BehavioursParse p = parseBehaviours(text);
  EXPECT_TRUE(p.ok()) << text;
  return p.behaviours.empty() ? Behaviour{} : p.behaviours[0];
}

std::vector<std::string> codes(const Diagnostics& d, Severity s = Severity::Error) {
  std::vector<std::string> out;
  for (const Diagnostic& x : d.items())
    if (x.severity == s) out.push_back(x.code);
  return out;
}

TEST(Validator, TheBaseObjectIsValid) { EXPECT_TRUE(validateObject(base()).empty()); }

TEST(Validator, UnknownReferencesSuggestTheClosestName) {
  SmartObject o = base();
  o.behaviours.push_back(behaviour("behaviour b\n  goto frnt\n  gesture grap\n  play trun\nend\n"));
  const Diagnostics d = validateObject(o);
  ASSERT_EQ(codes(d), (std::vector<std::string>{"unknown-reference", "unknown-reference", "unknown-reference"}));
  EXPECT_EQ(d.items()[0].message, "unknown position 'frnt'");
  EXPECT_EQ(d.items()[0].suggestion, "did you mean 'front'?");
  EXPECT_EQ(d.items()[0].pointer, "/behaviours/0/instructions/0/position");
  EXPECT_EQ(d.items()[1].suggestion, "did you mean 'grasp'?");
  EXPECT_EQ(d.items()[2].suggestion, "did you mean 'turn'?");
}

TEST(Validator, GuardsThatCanNeverHold) {
  SmartObject o = base();
  o.behaviours.push_back(behaviour("behaviour b when state == of\n  wait 1\nend\n"));
  o.behaviours.push_back(behaviour("behaviour c when level > 3\n  wait 1\nend\n"));
  o.behaviours.push_back(behaviour("behaviour d when state == on and state == off\n  wait 1\nend\n"));
  o.behaviours.push_back(behaviour("behaviour e when level <= 3 and state != off\n  wait 1\nend\n"));
  const Diagnostics d = validateObject(o);
  ASSERT_EQ(codes(d), (std::vector<std::string>{"never-holds", "never-holds", "never-holds"}));
  EXPECT_EQ(d.items()[0].message, "the condition can never hold: 'of' is not a value of enum 'state'");
  EXPECT_EQ(d.items()[0].suggestion, "did you mean 'off'?");
  EXPECT_EQ(d.items()[1].message, "the condition can never hold: level > 3 is outside the range of 'level'");
  EXPECT_EQ(d.items()[2].pointer, "/behaviours/2/precondition/all/1");
}

TEST(Validator, TypesOfAssignmentsAndComparisons) {
  SmartObject o = base();
  o.behaviours.push_back(behaviour(
      "behaviour b\n  set state = true\n  set level = 2.5\n  set level = 7\n  set state += 1\n"
      "  check state < on\n  set level += 1\nend\n"));
  EXPECT_EQ(codes(validateObject(o)),
            (std::vector<std::string>{"type-mismatch", "type-mismatch", "out-of-range",
                                      "type-mismatch", "type-mismatch"}));
}

TEST(Validator, CallCyclesAreFound) {
  SmartObject o = base();
  o.behaviours.push_back(behaviour("behaviour a\n  call b\nend\n"));
  o.behaviours.push_back(behaviour("behaviour b\n  call c\nend\n"));
  o.behaviours.push_back(behaviour("behaviour c\n  call a\nend\n"));
  o.behaviours.push_back(behaviour("behaviour d\n  call d\nend\n"));
  const Diagnostics d = validateObject(o);
  ASSERT_EQ(codes(d), (std::vector<std::string>{"call-cycle", "call-cycle"}));
  EXPECT_EQ(d.items()[0].message, "behaviours call each other in a cycle: a -> b -> c -> a");
  EXPECT_EQ(d.items()[1].message, "behaviours call each other in a cycle: d -> d");
}

TEST(Validator, NamesMustBeUniqueIdentifiers) {
  SmartObject o = base();
  o.parts.push_back(o.parts[0]);
  o.positions[0].name = "2front";
  const Diagnostics d = validateObject(o);
  EXPECT_EQ(codes(d), (std::vector<std::string>{"duplicate-name", "bad-name"}));
  EXPECT_EQ(d.items()[0].message, "duplicate part name 'body' (first at parts/0)");
}

TEST(Validator, PhysicalRanges) {
  SmartObject o = base();
  o.parts[0].mass = -1;
  o.parts[0].geometry.radius = 0;
  o.parts[0].material.diffuse = 1.5;
  o.actions[0].axis = Vec3::Zero();
  o.actions[0].speed = 0;
  o.actions[0].initial = 2;
  o.positions[0].capacity = 0;
  o.gestures[0].approach = Vec3::Zero();
  o.gestures[0].posture.joints.pop_back();
  o.commands[0].moves[0].to = 5.0;
  EXPECT_EQ(codes(validateObject(o)),
            (std::vector<std::string>{"out-of-range", "out-of-range", "out-of-range", "zero-vector",
                                      "out-of-range", "out-of-range", "out-of-range", "out-of-range",
                                      "zero-vector", "wrong-size"}));
}

TEST(Validator, ParentCyclesAndMissingMeshes) {
  SmartObject o = base();
  Part a = o.parts[0];
  a.name = "a";
  a.parent = "b";
  Part b = a;
  b.name = "b";
  b.parent = "a";
  b.geometry.kind = Geometry::Kind::Mesh;
  b.geometry.mesh = "missing.obj";
  o.parts.push_back(a);
  o.parts.push_back(b);
  o.source.path = "/tmp/somod-validator-test/thing.smobj";
  const Diagnostics d = validateObject(o);
  EXPECT_EQ(codes(d), (std::vector<std::string>{"parent-cycle", "parent-cycle", "missing-file"}));
  ValidateOptions noFiles;
  noFiles.checkFiles = false;
  EXPECT_EQ(codes(validateObject(o, noFiles)), (std::vector<std::string>{"parent-cycle", "parent-cycle"}));
}

TEST(Validator, PosturesComeFromTheLibrary) {
  SmartObject o = base();
  o.gestures[0].posture = {"power_spere", {}};
  PostureLibrary lib;
  lib.add({"power_sphere", "", std::vector<double>(kPostureJoints, 0.0)});
  ValidateOptions options;
  options.postures = &lib;
  const Diagnostics d = validateObject(o, options);
  ASSERT_EQ(codes(d), (std::vector<std::string>{"unknown-reference"}));
  EXPECT_EQ(d.items()[0].suggestion, "did you mean 'power_sphere'?");
}

TEST(Validator, PlanWarnings) {
  SmartObject o = base();
  o.behaviours.push_back(behaviour("behaviour b capacity 2\n  goto front\n  attach body\n  join\nend\n"));
  const Diagnostics d = validateObject(o);
  EXPECT_TRUE(codes(d).empty());
  EXPECT_EQ(codes(d, Severity::Warning),
            (std::vector<std::string>{"capacity", "attach-without-gesture", "useless-join"}));
}

}  // namespace
}  // namespace somod::formats
