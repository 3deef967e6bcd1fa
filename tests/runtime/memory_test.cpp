// The visual memory fused over ticks (perception.md, "The visual memory"): an object watched
// for a while is one percept whose place gets more certain and stays on the object, and a
// region of another place does not drag a percept onto itself.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "look_util.h"
#include "somod/runtime/compile.h"
#include "somod/runtime/perceivers.h"

namespace somod::runtime {
namespace {

// The grasp world with retina perceivers, the agent's eyes on one of its primitives.
struct Watch {
  std::shared_ptr<const Model> model;
  std::unique_ptr<AgentPerceivers> perceivers;
  State state;
  int target = 2;  // the cylinder
  Vec3 centre;
  Vec3 from;
  std::vector<Percept> memory;

  Watch() {
    const CompileResult r =
        compileWorldFile(std::string(SOMOD_SAMPLES_DIR) + "/worlds/grasp.world.json");
    EXPECT_TRUE(r.ok());
    model = r.model;
    formats::Diagnostics d;
    perceivers = makePerceivers(*model, "retina", d);
    state = makeState(*model);
    centre = state.instances[static_cast<std::size_t>(target)].bounds.center();
    from = centre + Vec3(-1.6, 0.3, 0.0);
  }
  // One tick of watching (the agent a centimetre nearer each tick), remembering what it saw.
  void tick(int t) {
    test::aim(*model, state, from + 0.01 * t * (centre - from).normalized(), centre);
    state.tick = t;
    state.time = t * model->timeStep;
    state.agents[0].percepts = memory;
    Rng rng = Rng::stream(5, static_cast<std::uint64_t>(t), 0);
    perceivers->of(0).perceive(*model, state, 0, rng, memory);
  }
  // The first look's percept of the target moved by `offset` and made certain to a
  // centimetre, as the only thing remembered; the next tick is then watched.
  Percept misplaced(const Vec3& offset) {
    tick(0);
    EXPECT_EQ(ofTarget().size(), 1u) << "the first look recognises the cylinder";
    Percept p = ofTarget().empty() ? Percept{} : *ofTarget()[0];
    p.position += offset;
    p.covariance = 1e-4 * Eigen::Matrix3d::Identity();
    p.error = 0.01;
    memory = {p};
    tick(1);
    return p;
  }
  std::vector<const Percept*> ofTarget() const {
    std::vector<const Percept*> out;
    for (const Percept& p : memory)
      if (p.instance == target) out.push_back(&p);
    return out;
  }
};

TEST(Memory, AnObjectWatchedIsOnePerceptWhosePlaceGetsMoreCertain) {
  Watch w;
  ASSERT_TRUE(w.perceivers);
  w.tick(0);
  ASSERT_EQ(w.ofTarget().size(), 1u) << "the first look recognises the cylinder";
  // The largest deviation on the floor (the strips' regions say nothing of height, and the
  // height's deviation only grows with the time gone by).
  const auto onFloor = [](const Percept& p) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> e(p.covariance.topLeftCorner<2, 2>());
    return std::sqrt(e.eigenvalues().maxCoeff());
  };
  const double firstDeviation = onFloor(*w.ofTarget()[0]);
  for (int t = 1; t <= 25; ++t) {
    w.tick(t);
    ASSERT_EQ(w.ofTarget().size(), 1u) << "tick " << t << ": one percept of the cylinder";
  }
  const Percept& p = *w.ofTarget()[0];
  const double range = (w.centre - eyePoses(*w.model, w.state, 0).left).norm();
  // The strips' regions say where it stands on the floor; the fused place stays within 2% of
  // the range there (2.0 cm off, the first look's 1.9 cm: 26 ticks of regions agree on that
  // offset, a bias of the strips' place from this side that fusing cannot take out; what it
  // takes out is noise, and the deviation falls).
  EXPECT_LT((p.position - w.centre).head<2>().norm(), 0.02 * range);
  EXPECT_LT(onFloor(p), 0.7 * firstDeviation) << "25 ticks of regions taken in";
  // A covariance: symmetric, positive definite, its largest deviation the percept's error.
  EXPECT_TRUE(p.covariance.isApprox(p.covariance.transpose()));
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(p.covariance);
  EXPECT_GT(eigen.eigenvalues().minCoeff(), 0.0);
  EXPECT_NEAR(p.error, std::sqrt(eigen.eigenvalues().maxCoeff()), 1e-12);
  EXPECT_NEAR(p.distance, (p.position - eyePoses(*w.model, w.state, 0).left).norm(), 1e-9);
}

// A percept 0.2 m behind the cylinder along the line of sight, certain to a centimetre (as a
// stereo mismatch would put it): the cylinder's regions are near enough to keep it, being
// off along the ray by less than the strips' error for half a pixel, but too far off to
// take in, and leave its place as it was (they used to move it onto themselves).
TEST(Memory, ARegionOffAlongTheRayKeepsAPerceptButDoesNotMoveIt) {
  Watch w;
  ASSERT_TRUE(w.perceivers);
  // Classified a tick ago: fresh (a look, if any, is at another object).
  const Percept behind = w.misplaced(0.2 * (w.centre - w.from).normalized());
  const auto kept = std::find_if(w.memory.begin(), w.memory.end(), [&](const Percept& p) {
    return p.classifiedAt == behind.classifiedAt;
  });
  ASSERT_NE(kept, w.memory.end()) << "kept";
  EXPECT_EQ(kept->position, behind.position);
  EXPECT_EQ(kept->seenAt, w.state.time) << "seen";
  EXPECT_GT(kept->error, behind.error) << "less certain for the time gone by";
}

// The same percept 0.3 m to the side (about 14 pixels at 1.6 m): that is another place, so
// the cylinder's region is new to attention, looked at and recognised on the next tick,
// and the percept beside it is left alone.
TEST(Memory, ARegionBesideAPerceptIsAnotherObject) {
  Watch w;
  ASSERT_TRUE(w.perceivers);
  const Percept beside = w.misplaced(0.3 * (w.centre - w.from).cross(Vec3::UnitZ()).normalized());
  int besides = 0, looked = 0;
  for (const Percept& p : w.memory) {
    besides += p.position == beside.position && p.seenAt == beside.seenAt;
    looked += p.classifiedAt == w.state.time && (p.position - w.centre).head<2>().norm() < 0.05;
  }
  EXPECT_EQ(besides, 1) << "unchanged, not seen";
  EXPECT_EQ(looked, 1) << "the cylinder recognised where it is";
}

}  // namespace
}  // namespace somod::runtime
