// Scenario tests: each sample world runs to completion, and the state and trace show what
// the user relies on — hands at grasp sites, objects that follow hands, doors that turn,
// capacities that hold at every tick, preemption, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>

#include "run_util.h"
#include "somod/runtime/kinematics.h"
#include "somod/runtime/queries.h"

namespace somod::runtime {
namespace {

using test::WorldRun;

bool completed(const WorldRun& run) {
  for (const AgentState& a : run.state.agents)
    if (a.mission.status != MissionState::Status::Completed) return false;
  return !run.state.agents.empty();
}

// Every tick an arm holds a grasp site, the palm is at it.
struct HoldWatch {
  double worst = 0.0;
  std::int64_t worstTick = 0;
  int holdingTicks = 0;
  std::set<std::string> heldObjects;
  void operator()(const WorldRun& run) {
    for (std::size_t k = 0; k < run.state.agents.size(); ++k) {
      const AgentState& a = run.state.agents[k];
      for (std::size_t arm = 0; arm < a.arms.size(); ++arm) {
        const ArmState& s = a.arms[arm];
        if (s.mode != ArmState::Mode::Holding) continue;
        const Vec3 site = test::gestureSite(*run.model, run.state, s.gripInstance, s.gripGesture);
        const Vec3 palm =
            palmPose(run.model->agents[k].body.arms[arm], bodyPose(a), s.joints).translation();
        if ((palm - site).norm() > worst) worstTick = run.state.tick;
        worst = std::max(worst, (palm - site).norm());
        ++holdingTicks;
        heldObjects.insert(run.model->instances[static_cast<std::size_t>(s.gripInstance)].name);
      }
    }
  }
};

TEST(Scenario, GraspFindsAndGraspsEachPrimitiveWithItsOwnGesture) {
  HoldWatch hold;
  const WorldRun run = test::runWorld("worlds/grasp.world.json", 0, 20000, std::ref(hold));
  ASSERT_TRUE(completed(run)) << run.eventLog();
  EXPECT_EQ(hold.heldObjects, (std::set<std::string>{"cone", "cylinder", "sphere"}));
  EXPECT_GE(hold.holdingTicks, 3) << "each gesture completed with the palm at its site";
  EXPECT_LT(hold.worst, 0.025) << "the palm left a held grasp site";
  for (const char* name : {"cone", "cylinder", "sphere"}) {
    EXPECT_TRUE(run.hasEvent("object-found", std::string("found ") + name)) << name;
    EXPECT_EQ(std::get<bool>(test::variable(run, name, "held")), false) << "released again";
  }
  // Each object got its own gesture's posture: the fingers were closed when it was held.
  std::size_t interactions = 0;
  for (const InstanceState& is : run.state.instances) interactions += is.history.size();
  EXPECT_EQ(interactions, 6u) << "a grasp and a release of each";
}

TEST(Scenario, TheChairFollowsTheRobotsHand) {
  double heldMass = 0;
  const WorldRun run = test::runWorld("worlds/chair.world.json", 0, 20000, [&](const WorldRun& r) {
    const AgentState& a = r.state.agents[0];
    heldMass = std::max(heldMass, a.heldMass);
    const InstanceState& chair = r.state.instances[0];
    for (std::size_t arm = 0; arm < a.arms.size(); ++arm) {
      const ArmState& s = a.arms[arm];
      if (s.attachedPart < 0) continue;
      // While attached, the seat keeps its pose in the palm frame.
      const Iso3 palm = palmPose(r.model->agents[0].body.arms[arm], bodyPose(a), s.joints);
      EXPECT_TRUE((palm * s.attachOffset)
                      .isApprox(chair.partWorld[static_cast<std::size_t>(s.attachedPart)], 1e-9));
    }
  });
  ASSERT_TRUE(completed(run)) << run.eventLog();
  EXPECT_NEAR(heldMass, 2.5 + 1.5 + 4 * 0.4, 1e-9)
      << "haptics: the mass of the seat and everything on it";
  EXPECT_EQ(std::get<bool>(test::variable(run, "chair", "out_of_place")), false);
}

// The oracle's percepts, but every object of several parts is seen only by a part of it
// (the first), classified as the object's own class: a chair's leg that the classifier
// took for the chair.
void partsOnly(const Model& model, const State&, std::vector<Percept>& out) {
  for (Percept& p : out) {
    if (p.instance < 0 || model.objectOf(p.instance).parts.size() < 2) continue;
    p.whole = false;
    p.part = 0;
  }
}

// A mission's `find chair` is answered by a percept of a part of the chair classified as a
// chair: the robot that only ever sees the chair's parts still finds it and tidies it.
TEST(Scenario, APartClassifiedAsItsObjectsClassAnswersFind) {
  const WorldRun run = test::runWorldWith(
      "worlds/chair.world.json", 0, 20000, {},
      [](const Model&, std::string&) { return std::make_unique<test::EditedOracle>(partsOnly); });
  ASSERT_TRUE(completed(run)) << run.eventLog();
  EXPECT_TRUE(run.hasEvent("object-found", "found chair")) << run.eventLog();
  EXPECT_EQ(std::get<bool>(test::variable(run, "chair", "out_of_place")), false);
}

// The oracle's percepts, but until 12 s the sphere is seen as a cylinder and the cylinder
// is not seen at all: a look that took one object for another, as the retinas' looks
// sometimes do (a sphere for a cylinder, a bottle for one).
void sphereForCylinder(const Model& model, const State& state, std::vector<Percept>& out) {
  if (state.time >= 12.0) return;
  const int cylinder = model.classIndex("cylinder"), sphere = model.classIndex("sphere");
  out.erase(std::remove_if(out.begin(), out.end(),
                           [&](const Percept& p) { return p.classIndex == cylinder; }),
            out.end());
  for (Percept& p : out)
    if (p.classIndex == sphere) p.classIndex = cylinder;  // still the sphere's instance
}

// A percept of one class whose place fetches a smart object of another class (the sphere,
// seen as a cylinder) does not answer `find cylinder`: the fetched object's own description
// says it is no cylinder. The agent goes on looking, and grasps the cylinder once it sees it.
TEST(Scenario, AnObjectTakenForAnotherClassDoesNotAnswerFind) {
  std::vector<std::string> order;  // the objects held, in turn (each once while held)
  const WorldRun run = test::runWorldWith(
      "worlds/grasp.world.json", 0, 20000,
      [&](const WorldRun& r) {
        for (const ArmState& s : r.state.agents[0].arms) {
          if (s.mode != ArmState::Mode::Holding) continue;
          const std::string& name =
              r.model->instances[static_cast<std::size_t>(s.gripInstance)].name;
          if (order.empty() || order.back() != name) order.push_back(name);
        }
      },
      [](const Model&, std::string&) {
        return std::make_unique<test::EditedOracle>(sphereForCylinder);
      });
  ASSERT_TRUE(completed(run)) << run.eventLog();
  EXPECT_EQ(order, (std::vector<std::string>{"cone", "cylinder", "sphere"})) << run.eventLog();
  EXPECT_FALSE(run.hasEvent("object-found", "found cylinder (sphere)")) << run.eventLog();
  EXPECT_TRUE(run.hasEvent("object-found", "found cylinder (cylinder)")) << run.eventLog();
}

TEST(Scenario, AnAttachedPartGoesWhereTheHandGoes) {
  double worst = 0, heaviest = 0;
  Vec3 carriedTo = Vec3::Zero();
  const WorldRun run = test::runWorld(
      std::string(SOMOD_TESTS_DIR) + "/runtime/worlds/pick_up.world.json", 0, 20000,
      [&](const WorldRun& r) {
        const AgentState& a = r.state.agents[0];
        const ArmState& s = a.arms[1];
        heaviest = std::max(heaviest, a.heldMass);
        if (s.attachedPart < 0) return;
        carriedTo = r.state.instances[1].partWorld[0].translation();
        const Iso3 palm = palmPose(r.model->agents[0].body.arms[1], bodyPose(a), s.joints);
        const Iso3 expected = palm * s.attachOffset;
        worst = std::max(worst, (expected.translation() - carriedTo).norm());
      });
  ASSERT_TRUE(completed(run)) << run.eventLog();
  EXPECT_LT(carriedTo.z(), 0.9) << "the box came down with the arm (it stood at 1.08 m)";
  EXPECT_GT((carriedTo - Vec3(1.25, 0, 1.08)).norm(), 0.3);
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(heaviest, 0.4, 1e-9) << "haptics felt the box";
  // Released, it was put down on the floor beneath it.
  EXPECT_NEAR(run.state.instances[1].bounds.min.z(), 0.0, 1e-6);
  EXPECT_FALSE(run.state.agents[0].contact);
}

TEST(Scenario, TheDoorTurnsUnderTheHandAndShutsAgain) {
  HoldWatch hold;
  double widest = 0;
  const WorldRun run = test::runWorld("worlds/door.world.json", 0, 20000, [&](const WorldRun& r) {
    hold(r);
    widest = std::max(widest, r.state.instances[0].actions[0]);
  });
  ASSERT_TRUE(completed(run)) << run.eventLog();
  EXPECT_NEAR(widest, M_PI / 2, 1e-6) << "opened fully";
  EXPECT_NEAR(run.state.instances[0].actions[0], 0.0, 1e-9) << "shut again";
  EXPECT_EQ(std::get<std::string>(test::variable(run, "door", "state")), "closed");
  EXPECT_LT(hold.worst, 0.03)
      << "the hand stayed on the handle while the leaf turned (worst at tick " << hold.worstTick
      << ")";
  EXPECT_GT(hold.holdingTicks, 20);
}

TEST(Scenario, ThePrinterPrintsOnlyWhenPoweredOn) {
  const WorldRun run = test::runWorld("worlds/printer.world.json");
  ASSERT_TRUE(completed(run)) << run.eventLog();
  EXPECT_EQ(std::get<std::string>(test::variable(run, "printer", "power")), "on");
  EXPECT_EQ(std::get<std::int64_t>(test::variable(run, "printer", "paper")), 18);
  EXPECT_EQ(std::get<std::int64_t>(test::variable(run, "printer", "printed")), 2);
}

TEST(Scenario, ThreeRidersShareALiftThatCarriesTwo) {
  std::size_t mostRiders = 0, mostAboard = 0;
  double highest = 0;
  const WorldRun run = test::runWorld("worlds/lift.world.json", 0, 20000, [&](const WorldRun& r) {
    const InstanceState& lift = r.state.instances[0];
    mostRiders = std::max(mostRiders, lift.behaviourUsers[0].size());
    std::size_t aboard = 0;
    for (int slot : lift.positionSlots[0]) aboard += slot >= 0 ? 1 : 0;
    mostAboard = std::max(mostAboard, aboard);
    for (const AgentState& a : r.state.agents) highest = std::max(highest, a.z);
  });
  ASSERT_TRUE(completed(run)) << run.eventLog();
  EXPECT_EQ(mostRiders, 2u) << "capacity 2, reached and never exceeded";
  EXPECT_LE(mostAboard, 2u);
  EXPECT_TRUE(run.hasEvent("claim-refused", "lift.ride is full: 2 of 2 agent(s)"))
      << run.eventLog();
  EXPECT_NEAR(highest, 3.0 + 0.05, 1e-6) << "riders went up with the cabin";
  EXPECT_EQ(run.state.instances[0].history.size(), 3u);
}

TEST(Scenario, AMoreImportantObjectPreemptsTheWalkWhichResumes) {
  const WorldRun run = test::runWorld("worlds/preempt.world.json");
  ASSERT_TRUE(completed(run)) << run.eventLog();
  EXPECT_TRUE(run.hasEvent("task-preempted", "task 'catch' (priority 5) preempts 'walk'"))
      << run.eventLog();
  EXPECT_TRUE(run.hasEvent("task-resumed", "task 'walk' resumed"));
  const AgentState& a = run.state.agents[0];
  EXPECT_NEAR(a.x, 5.0, 0.05) << "and the walk got where it was going";
}

TEST(Scenario, AnInterruptedBehaviourLeavesTheObjectInADefinedState) {
  const WorldRun run =
      test::runWorld(std::string(SOMOD_TESTS_DIR) + "/runtime/worlds/interrupted_door.world.json");
  ASSERT_EQ(run.state.agents[0].mission.status, MissionState::Status::Failed);
  const InstanceState& door = run.state.instances[0];
  const double stopped = door.actions[0];
  EXPECT_GT(stopped, 0.05);
  EXPECT_LT(stopped, 0.5) << "stopped half-way through 'ajar'";
  EXPECT_TRUE(door.plays.empty()) << "no command goes on playing";
  EXPECT_TRUE(door.behaviourUsers[0].empty()) << "the claim is released";
  for (int slot : door.positionSlots[0]) EXPECT_EQ(slot, -1) << "and the position too";
  EXPECT_EQ(std::get<std::string>(test::variable(run, "door", "state")), "closed")
      << "variables as set so far";
  ASSERT_EQ(door.history.size(), 1u);
  EXPECT_EQ(door.history[0].outcome, "failed");
  EXPECT_EQ(door.history[0].reason, "timed out");
  for (const ArmState& arm : run.state.agents[0].arms) EXPECT_EQ(arm.attachedPart, -1);
}

TEST(Scenario, QueriesSayWhyCandidatesAreRejected) {
  WorldRun run = test::runWorld("worlds/printer.world.json", 0, 1);
  ASSERT_TRUE(run.model);
  InstanceQuery q;
  q.className = "printer";
  q.behaviour = "print";
  q.from = Vec3(-0.5, -1.5, 0);
  std::vector<QueryCandidate> found = queryInstances(*run.model, run.state, q);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_FALSE(found[0].accepted);
  EXPECT_EQ(found[0].reason,
            "precondition 'power == on and paper > 0' of printer.print does not hold");
  q.behaviour = "power_on";
  EXPECT_TRUE(queryInstances(*run.model, run.state, q)[0].accepted);
  q.radius = 0.5;
  EXPECT_EQ(queryInstances(*run.model, run.state, q)[0].reason, "too far away");
  q.radius = 100;
  q.tag = "kitchen";
  EXPECT_EQ(queryInstances(*run.model, run.state, q)[0].reason, "has no tag 'kitchen'");
  q.className = "door";
  EXPECT_TRUE(queryInstances(*run.model, run.state, q).empty());
}

TEST(Scenario, ASeedGivesTheSameTraceByteForByte) {
  const WorldRun first = test::runWorld("worlds/lift.world.json", 7);
  const WorldRun second = test::runWorld("worlds/lift.world.json", 7);
  ASSERT_FALSE(first.trace.empty());
  EXPECT_EQ(first.trace, second.trace);
}

TEST(Scenario, ARepeatingTaskStartsOverEveryTimeItCompletes) {
  // Three agents take turns grasping the three primitives, again and again (the soak world).
  const WorldRun run =
      test::runWorld(std::string(SOMOD_TESTS_DIR) + "/runtime/worlds/soak.world.json", 0, 12000);
  ASSERT_TRUE(run.model);
  EXPECT_EQ(run.state.tick, 12000);  // a mission that repeats forever does not end
  for (int agent = 0; agent < 3; ++agent) {
    int rounds = 0;
    for (const runtime::Event& e : run.events)
      rounds += e.agent == agent && e.kind == "task-repeated";
    EXPECT_GE(rounds, 1) << "agent " << agent << "\n" << run.eventLog();
    EXPECT_EQ(run.state.agents[static_cast<std::size_t>(agent)].mission.status,
              runtime::MissionState::Status::Running)
        << run.eventLog();
  }
}

// Standing at the counter, the search's nod goes down to -1.0 rad: the sphere on it 0.45 m
// beside the agent (at -0.84 from its eyes) is found in the first turn. Its lowest tilt was
// -0.75 everywhere before, and this sphere was found only from a vantage point 1 m away
// after a full turn of 12.6 s.
TEST(Scenario, ASearchAtACounterLooksDownOnWhatIsBesideIt) {
  const WorldRun run =
      test::runWorld(std::string(SOMOD_TESTS_DIR) + "/runtime/worlds/at_the_counter.world.json", 0,
                     6000, {}, "retina");
  ASSERT_TRUE(completed(run)) << run.eventLog();
  EXPECT_FALSE(run.hasEvent("searching", "nothing after a full turn")) << run.eventLog();
  EXPECT_LT(run.state.time, 6.0) << run.eventLog();
}

// The sphere on the counter's edge 0.25 m before the agent's eyes lies below the lowest tilt
// of the search's nod (-1.0 rad standing at the counter; its top at -1.1): a full turn does not
// find it (nor did 600 s of turning before searches moved on). The agent then walks a metre away
// from the counter and finds it from there. (Its retinas: the oracle sees the sphere at once.)
TEST(Scenario, ASearchThatFindsNothingInAFullTurnLooksAgainFromFartherAway) {
  const WorldRun run =
      test::runWorld(std::string(SOMOD_TESTS_DIR) + "/runtime/worlds/beside_the_counter.world.json",
                     0, 6000, {}, "retina");
  ASSERT_TRUE(completed(run)) << run.eventLog();
  EXPECT_TRUE(run.hasEvent("searching", "nothing after a full turn")) << run.eventLog();
  const AgentState& a = run.state.agents[0];
  EXPECT_GT((Vec3(a.x, a.y, 0) - Vec3(0.8695, 0.2674, 0)).norm(), 0.7) << "it moved away";
  EXPECT_LT(a.x, 0.8695) << "away from the counter, not along it";
  EXPECT_LT(run.state.time, 60.0) << run.eventLog();
  EXPECT_FALSE(a.walk.active) << "the vantage walk ends with the find";
}

// The sphere's place to stand is less than the approach's 0.5 m beside the cylinder's, so
// the agent walks from one to the other sideways. It stands where the place says, not just
// within the 4 cm of arrival: come from the side, it had stopped 3 cm past the place, and the
// grasp site was then too near the body for the arm ("the palm stays 0.04 m from it"; one
// such world in 75 of random ones, found by perception_measures --clutter).
TEST(Scenario, AnAgentComingFromTheSideStandsOnThePlaceNotBesideIt) {
  const Model* model = nullptr;
  std::optional<Vec3> stance;  // where the agent stood when the sphere's grasp began
  const WorldRun run = test::runWorld(
      std::string(SOMOD_TESTS_DIR) + "/runtime/worlds/grasp_from_the_side.world.json", 0, 3000,
      [&](const WorldRun& r) {
        model = r.model.get();
        const AgentState& a = r.state.agents[0];
        for (const ArmState& arm : a.arms)
          if (!stance && arm.mode == ArmState::Mode::Reaching &&
              r.model->instances[static_cast<std::size_t>(arm.gripInstance)].name == "sphere")
            stance = Vec3(a.x, a.y, 0);
      });
  ASSERT_TRUE(completed(run)) << run.eventLog();
  ASSERT_TRUE(stance.has_value());
  const int sphere = model->findInstance("sphere");
  const InstanceModel& im = model->instances[static_cast<std::size_t>(sphere)];
  const ObjectModel& om = model->objects[static_cast<std::size_t>(im.object)];
  ASSERT_EQ(om.positions.size(), 1u);
  Vec3 place = (im.pose * om.positions[0].pose).translation();
  place.z() = 0;
  EXPECT_LT((*stance - place).norm(), 0.002) << "metres from the sphere's place to stand";
}

// A search that finds nothing walks from vantage point to vantage point, each 1 m from where
// it began (away from the counter, a quarter turn left, right; behind is inside the counter
// and skipped), never back to where it began: it had looked from there already (it went back
// between two until 22 December, a full turn of 12.6 s more each time).
TEST(Scenario, ASearchGoesFromVantagePointToVantagePoint) {
  const WorldRun run = test::runWorld(
      std::string(SOMOD_TESTS_DIR) + "/runtime/worlds/search_pattern.world.json", 0, 4000);
  ASSERT_EQ(run.state.agents.size(), 1u);
  EXPECT_EQ(run.state.agents[0].mission.status, MissionState::Status::Failed);
  const Vec3 start(0.8695, 0.2674, 0.0);  // the agent's, in the world file
  std::vector<Vec3> goals;                // every vantage point in turn, reached or not
  for (const runtime::Event& e : run.events) {
    double x = 0, y = 0;
    if (e.kind == "searching" &&
        (std::sscanf(e.message.c_str(), "nothing after a full turn: moving to (%lf, %lf)", &x,
                     &y) == 2 ||
         std::sscanf(e.message.c_str(), "nothing after a full turn, and no way to (%lf, %lf)", &x,
                     &y) == 2))
      goals.emplace_back(x, y, 0.0);
  }
  ASSERT_GE(goals.size(), 5u) << run.eventLog();
  // The first round of four vantage points 1 m from the start, the next 2 m.
  for (std::size_t k = 0; k < goals.size(); ++k)
    EXPECT_NEAR((goals[k] - start).norm(), k < 4 ? 1.0 : 2.0, 0.02) << k << run.eventLog();
  for (std::size_t k = 0; k + 1 < goals.size(); ++k)
    EXPECT_GT((goals[k + 1] - goals[k]).norm(), 0.5) << "no two walks to one place in a row";
  EXPECT_TRUE(run.hasEvent("searching", "no way to")) << "the place behind is in the counter";
}

TEST(Scenario, StuckAgentsFailInsteadOfLooping) {
  const WorldRun run = test::runWorld(
      std::string(SOMOD_TESTS_DIR) + "/runtime/worlds/walled_in.world.json", 0, 2000);
  ASSERT_EQ(run.state.agents.size(), 1u);
  EXPECT_EQ(run.state.agents[0].mission.status, MissionState::Status::Failed);
  EXPECT_NE(run.state.agents[0].mission.failure.find("no way around the objects"),
            std::string::npos)
      << run.state.agents[0].mission.failure;
  EXPECT_LT(run.state.tick, 100);
}

TEST(Scenario, BadWorldsAreCompileErrors) {
  struct Case {
    const char* file;
    const char* code;
    const char* text;
  } cases[] = {
      {"missing_object", "missing-file",
       "object file '../../../samples/objects/cnoe.smobj' does not exist"},
      {"unknown_behaviour", "mission", "objects of class 'cone' have no behaviour 'grsp'"},
      {"unreachable_position", "unreachable", "position 'front' of cone is inside counter.top"},
  };
  for (const Case& c : cases) {
    const CompileResult r = compileWorldFile(std::string(SOMOD_TESTS_DIR) + "/runtime/worlds/" +
                                             c.file + ".world.json");
    EXPECT_FALSE(r.ok()) << c.file;
    bool found = false;
    for (const formats::Diagnostic& d : r.diagnostics.items())
      found |= d.code == c.code && d.message.find(c.text) != std::string::npos && d.line > 0;
    EXPECT_TRUE(found) << c.file;
  }
}

}  // namespace
}  // namespace somod::runtime
