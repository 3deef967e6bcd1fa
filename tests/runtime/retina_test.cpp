// Retinas against analytic expectations: silhouettes, Phong intensities, noise, disparity.
#include <gtest/gtest.h>

#include <cmath>

#include "somod/runtime/compile.h"
#include "somod/runtime/perception.h"
#include "somod/runtime/retina.h"

namespace somod::runtime {
namespace {

// A world of one sample object at `at`, lit by one light, no agents.
std::shared_ptr<const Model> world(const std::string& object, const Vec3& at, const Vec3& light) {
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

Iso3 eyeAt(const Vec3& p) {
  Iso3 e = Iso3::Identity();
  e.translation() = p;
  return e;
}

TEST(Retina, ASphereIsAsWideAsItsTangents) {
  // The sample sphere (radius 0.06 m) has its centre 0.06 m above its origin.
  const auto model = world("sphere", Vec3(1.0, 0, -0.06), Vec3(0, 0, 3));
  RetinaRenderer renderer(*model);
  const State state = makeState(*model);
  const auto scene = renderer.scene(state, {0});
  RetinaSpec spec;
  spec.width = 512;
  RetinaImage img;
  renderer.render(*scene, eyeAt(Vec3::Zero()), spec, 10.0, 0.0, nullptr, img);
  int covered = 0;
  for (int x = 0; x < img.width; ++x)
    covered += std::isfinite(img.depth[static_cast<std::size_t>(x)]) ? 1 : 0;
  const double expected = 2 * spec.focal() * std::tan(std::asin(0.06 / 1.0));
  EXPECT_NEAR(covered, expected, 2.0) << "pixels";
  // The nearest point is 0.94 m away, straight ahead.
  EXPECT_NEAR(img.depth[static_cast<std::size_t>(img.width / 2)], 0.94, 0.002);
}

TEST(Retina, AFaceFacingTheEyeHasItsPhongIntensity) {
  // The sample box (0.08 x 0.12 x 0.16 m, centre 0.08 m up) seen along +x: its -x face.
  const Vec3 light(-2.0, 0.0, 0.0);
  const auto model = world("box", Vec3(1.0, 0, -0.08), light);
  RetinaRenderer renderer(*model);
  const State state = makeState(*model);
  const auto scene = renderer.scene(state, {0});
  RetinaSpec spec;
  RetinaImage img;
  renderer.render(*scene, eyeAt(Vec3::Zero()), spec, 10.0, 0.0, nullptr, img);
  const formats::Material& m = model->objects[0].parts[0].material;
  // Normal (-1, 0, 0) points at the light and at the eye: diffuse 1, specular 1.
  const Vec3 rgb = m.diffuse * m.color + m.specular * Vec3::Ones();
  const double expected = 0.2126 * rgb.x() + 0.7152 * rgb.y() + 0.0722 * rgb.z();
  EXPECT_NEAR(img.at(spec.width / 2), std::min(expected, 1.0), 1e-4);
  EXPECT_EQ(img.at(0), 0.0f) << "background is dark";
}

TEST(Retina, NoiseIsGaussianWithTheGivenSigma) {
  const auto model = world("box", Vec3(0.3, 0, -0.08), Vec3(-2, 0, 0.3));
  RetinaRenderer renderer(*model);
  const State state = makeState(*model);
  const auto scene = renderer.scene(state, {0});
  RetinaSpec spec;
  spec.width = 8;
  spec.fieldOfView = 0.05;  // every pixel on the flat face
  RetinaImage clean, noisy;
  renderer.render(*scene, eyeAt(Vec3::Zero()), spec, 10.0, 0.0, nullptr, clean);
  Rng rng(42);
  double sum = 0, sumSq = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    renderer.render(*scene, eyeAt(Vec3::Zero()), spec, 10.0, 0.05, &rng, noisy);
    for (int x = 0; x < spec.width; ++x) {
      const double e = noisy.at(x) - clean.at(x);
      sum += e;
      sumSq += e * e;
    }
  }
  const double mean = sum / (n * spec.width),
               sd = std::sqrt(sumSq / (n * spec.width) - mean * mean);
  EXPECT_GT(clean.at(4), 0.3f);
  EXPECT_LT(clean.at(4), 0.7f) << "away from the clamps at 0 and 1";
  EXPECT_NEAR(mean, 0.0, 0.002);
  EXPECT_NEAR(sd, 0.05, 0.002);
}

TEST(Retina, DisparityHasTheSignAndSizeOfStereoGeometry) {
  const double depth = 1.5, baseline = 0.065;
  const auto model = world("cylinder", Vec3(depth, 0, -0.1), Vec3(0, 0, 3));
  RetinaRenderer renderer(*model);
  const State state = makeState(*model);
  const auto scene = renderer.scene(state, {0});
  RetinaSpec spec;
  RetinaImage left, right;
  renderer.render(*scene, eyeAt(Vec3(0, baseline / 2, 0)), spec, 10.0, 0.0, nullptr, left);
  renderer.render(*scene, eyeAt(Vec3(0, -baseline / 2, 0)), spec, 10.0, 0.0, nullptr, right);
  const std::vector<float> d =
      stripDisparity(left.intensity.data(), right.intensity.data(), spec.width, 7, 32, 0.05);
  // Parallel eyes: an object straight ahead is right of centre in the left eye: d = f B / Z.
  std::vector<float> valid;
  for (float x : d)
    if (!std::isnan(x)) valid.push_back(x);
  ASSERT_FALSE(valid.empty());
  std::sort(valid.begin(), valid.end());
  const double median = valid[valid.size() / 2];
  EXPECT_NEAR(median, spec.focal() * baseline / (depth - 0.04), 0.4);
  const int centre = spec.width / 2;
  const Vec3 p =
      triangulate(Vec3(0, baseline / 2, 0), pixelDirection(spec, centre + 0.5, 0.5),
                  Vec3(0, -baseline / 2, 0), pixelDirection(spec, centre + 0.5 - median, 0.5));
  EXPECT_NEAR(p.x(), depth - 0.04, 0.05) << "triangulated to the cylinder's front";
}

TEST(Retina, RaysInPacketsStreamsAndOneByOneAgree) {
  const auto model = world("cone", Vec3(1.0, 0.02, -0.1), Vec3(1, 2, 3));
  RetinaRenderer renderer(*model);
  const State state = makeState(*model);
  const auto scene = renderer.scene(state, {0});
  RetinaSpec spec;
  spec.width = 37;  // not a multiple of the packet size
  spec.height = 11;
  RetinaImage a, b, c;
  renderer.render(*scene, eyeAt(Vec3::Zero()), spec, 10.0, 0.0, nullptr, a, RayMode::Single);
  renderer.render(*scene, eyeAt(Vec3::Zero()), spec, 10.0, 0.0, nullptr, b, RayMode::Packet8);
  renderer.render(*scene, eyeAt(Vec3::Zero()), spec, 10.0, 0.0, nullptr, c, RayMode::Stream);
  EXPECT_EQ(a.intensity, b.intensity);
  EXPECT_EQ(a.intensity, c.intensity);
  int hit = 0;
  for (int i : a.instance) hit += i == 0 ? 1 : 0;
  EXPECT_GT(hit, 10);
}

}  // namespace
}  // namespace somod::runtime
