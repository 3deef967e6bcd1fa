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

// Class evidence fused over looks (perception.md): the cylinder's percept made one that looks
// had agreed was a sphere (the sphere 9 nats ahead of every other class) and left to go stale,
// every other region in view fresh. The next look, at the cylinder, does not overturn it, but
// each look adds to the cylinder's evidence until it is the cylinder again.
TEST(Memory, OneContraryLookDoesNotOverturnWhatSeveralAgreedOn) {
  Watch w;
  ASSERT_TRUE(w.perceivers);
  const int cylinder = w.model->classIndex("cylinder");
  const int sphere = w.model->classIndex("sphere");
  ASSERT_GE(sphere, 0);
  int t = 0;
  for (; t < 10; ++t) w.tick(t);  // everything in view looked at
  ASSERT_EQ(w.ofTarget().size(), 1u);
  const Percept& seen = *w.ofTarget()[0];
  ASSERT_EQ(seen.classIndex, cylinder);
  // A look's evidence: one log per class of the world, relative to the best, floored at -9;
  // the confidence is the best class's softmax.
  ASSERT_EQ(seen.evidence.size(), w.model->classes.size());
  double sum = 0;
  for (double e : seen.evidence) {
    EXPECT_LE(e, 0.0);
    EXPECT_GE(e, -9.0);
    sum += std::exp(e);
  }
  EXPECT_EQ(seen.evidence[static_cast<std::size_t>(cylinder)], 0.0);
  EXPECT_NEAR(seen.confidence, 1.0 / sum, 1e-12);

  const auto stale = [&](int as) {
    for (Percept& p : w.memory)  // the percept of the cylinder's place, whatever its class
      if ((p.position - w.centre).head<2>().norm() < 0.1) {
        if (as >= 0) {
          p.evidence.assign(p.evidence.size(), -9.0);
          p.evidence[static_cast<std::size_t>(as)] = 0.0;
          p.classIndex = as;
        }
        p.classifiedAt = w.state.time - 5.0;  // seconds: attention goes back to it
      }
  };
  stale(sphere);
  double behind = -9.0;  // the cylinder's evidence against the best
  int looks = 0;
  for (; looks < 12; ++looks) {
    w.tick(t++);
    const auto at = std::find_if(w.memory.begin(), w.memory.end(),
                                 [&](const Percept& p) { return p.classifiedAt == w.state.time; });
    ASSERT_NE(at, w.memory.end()) << "look " << looks << ": the stale percept looked at again";
    if (at->classIndex == cylinder) {
      EXPECT_EQ(at->instance, w.target) << "the cylinder again, and so its instance";
      break;
    }
    EXPECT_EQ(at->classIndex, sphere) << "look " << looks << ": not yet overturned";
    const double now = at->evidence[static_cast<std::size_t>(cylinder)];
    EXPECT_GT(now, behind) << "look " << looks << ": each look at the cylinder adds to it";
    behind = now;
    stale(-1);
  }
  EXPECT_GE(looks, 1) << "one look does not overturn what several agreed on";
  EXPECT_LT(looks, 12) << "looks at the cylinder overturn it in the end";
}

}  // namespace
}  // namespace somod::runtime
