// Worlds of one sample object and eyes placed by hand, for the retina and look tests.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "somod/runtime/compile.h"
#include "somod/runtime/perception.h"

namespace somod::runtime::test {

// A world of one sample object at `at`, lit by one light, no agents.
inline std::shared_ptr<const Model> world(const std::string& object, const Vec3& at,
                                          const Vec3& light) {
  formats::WorldSpec w;
  w.source.path = std::string(SOMOD_SAMPLES_DIR) + "/worlds/test.world.json";
  w.ambient = 0.0;
  formats::ObjectInstance o;
  o.name = "it";
  o.file = "../objects/" + object + ".smobj";
  o.pose.translation = at;
  w.objects.push_back(o);
  formats::Light l;
  l.position = light;
  w.lights.push_back(l);
  CompileResult r = compileWorld(w);
  EXPECT_TRUE(r.ok()) << (r.diagnostics.empty()
                              ? ""
                              : formats::formatDiagnostic(r.diagnostics.items()[0]));
  return r.model;
}

inline Iso3 eyeAt(const Vec3& p) {
  Iso3 e = Iso3::Identity();
  e.translation() = p;
  return e;
}

// Eyes 0.065 m apart at the origin, both verged on `target`.
inline EyePoses eyesOn(const Vec3& target) {
  EyePoses e;
  e.left = Vec3(0, 0.0325, 0);
  e.right = Vec3(0, -0.0325, 0);
  e.center = Vec3::Zero();
  e.gaze = target.normalized();
  e.leftDir = (target - e.left).normalized();
  e.rightDir = (target - e.right).normalized();
  return e;
}

}  // namespace somod::runtime::test
