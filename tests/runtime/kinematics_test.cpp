// Arms reach what they should: damped least squares from the rest pose to grasp sites in
// front of the body, with the palm pointing along the approach direction.
#include <gtest/gtest.h>

#include "somod/formats/body.h"
#include "somod/runtime/compile.h"
#include "somod/runtime/kinematics.h"

namespace somod::runtime {
namespace {

BodyModel body(const char* preset) {
  formats::Diagnostics d;
  const formats::BodySpec spec =
      formats::resolveBody(preset, resourceDir() + "/bodies", "w", "/body", d);
  EXPECT_TRUE(d.empty()) << (d.empty() ? "" : d.items()[0].message);
  return compileBody(spec);
}

struct Target {
  Vec3 site;
  Vec3 direction;
};

void expectReaches(const ArmModel& arm, const Target& t) {
  std::vector<double> q = arm.rest;
  double error = 1e9;
  for (int i = 0; i < 400; ++i)
    error = reachStep(arm, Iso3::Identity(), q, t.site, t.direction, 0.02);
  const Iso3 palm = palmPose(arm, Iso3::Identity(), q);
  std::string joints;
  for (double x : q) joints += std::to_string(x) + " ";
  EXPECT_LT(error, 0.01) << "site " << t.site.transpose() << " joints " << joints;
  EXPECT_GT((palm.linear() * Vec3::UnitX()).dot(t.direction.normalized()), 0.96)
      << "site " << t.site.transpose() << " joints " << joints;
  for (std::size_t j = 0; j < q.size(); ++j) {
    EXPECT_GE(q[j], arm.joints[j].min);
    EXPECT_LE(q[j], arm.joints[j].max);
  }
}

TEST(Kinematics, TheRestPoseHangsTheArmDown) {
  const BodyModel b = body("humanoid");
  ASSERT_EQ(b.arms.size(), 2u);
  EXPECT_EQ(b.arms[0].side, formats::Hand::Left);
  EXPECT_NEAR(b.arms[1].reach, 0.70, 1e-9);
  const Iso3 palm = palmPose(b.arms[1], Iso3::Identity(), b.arms[1].rest);
  EXPECT_LT(palm.translation().z(), 1.0) << "the palm hangs below the shoulder at rest";
  EXPECT_LT(palm.translation().y(), 0.0) << "the right arm is on the right";
}

TEST(Kinematics, HumanoidReachesGraspSitesInFront) {
  const BodyModel b = body("humanoid");
  const ArmModel& right = b.arms[1];
  for (const Target& t :
       {Target{{0.45, -0.2, 1.1}, {1, 0, 0}},          // a cone on a counter, from the side
        Target{{0.4, -0.15, 1.14}, {0.7, 0, -0.7}},    // a button pressed from above
        Target{{0.3, -0.25, 0.9}, {1, 0, -0.5}},       // low and down
        Target{{0.45, -0.14, 1.26}, {0.7, 0, -0.7}},   // above the printer's button
        Target{{0.535, -0.14, 1.14}, {0.7, 0, -0.7}},  // on it
        Target{{0.27, 0.0, 1.07}, {1, 0, 0}},          // before a sphere on a counter
        Target{{0.39, 0.0, 1.07}, {1, 0, 0}}})         // at it
    expectReaches(right, t);
  // A door handle ahead, approached toward the right: the left hand comes across.
  for (const Target& t : {Target{{0.357, 0.07, 1.05}, {0.746, -0.666, 0}},
                          Target{{0.447, -0.01, 1.05}, {0.746, -0.666, 0}}})
    expectReaches(b.arms[0], t);
}

TEST(Kinematics, RobotReachesToo) {
  const BodyModel b = body("stereo_head_robot");
  expectReaches(b.arms[0], {{0.55, 0.2, 0.9}, {1, 0, 0}});
}

TEST(Kinematics, UnreachableTargetsStopAtTheLimit) {
  const BodyModel b = body("humanoid");
  std::vector<double> q = b.arms[1].rest;
  double error = 0;
  for (int i = 0; i < 400; ++i)
    error = reachStep(b.arms[1], Iso3::Identity(), q, Vec3(2.0, -0.2, 1.4), Vec3::Zero(), 0.02);
  EXPECT_NEAR(error, 2.0 - 0.70, 0.02) << "stretched toward it, as far as the arm goes";
}

}  // namespace
}  // namespace somod::runtime
