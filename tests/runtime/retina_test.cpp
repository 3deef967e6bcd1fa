// Retinas against analytic expectations: silhouettes, Phong intensities, noise, disparity.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "retina_util.h"
#include "somod/runtime/compile.h"
#include "somod/runtime/perception.h"
#include "somod/runtime/random.h"
#include "somod/runtime/retina.h"

namespace somod::runtime {
namespace {

using test::eyeAt;
using test::eyesOn;
using test::world;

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

// The sample box (0.08 x 0.12 x 0.16 m, centre 0.08 m up) 1 m ahead, seen along +x from the
// origin with no noise under one light: its -x face across the middle of the strip.
RetinaImage boxFace(const Vec3& light, std::shared_ptr<const Model>& model) {
  model = world("box", Vec3(1.0, 0, -0.08), light);
  RetinaRenderer renderer(*model);
  const State state = makeState(*model);
  const auto scene = renderer.scene(state, {0});
  RetinaImage img;
  renderer.render(*scene, eyeAt(Vec3::Zero()), RetinaSpec(), 10.0, 0.0, nullptr, img);
  return img;
}

TEST(Retina, AFaceFacingTheEyeHasItsPhongIntensity) {
  std::shared_ptr<const Model> model;
  const RetinaImage img = boxFace(Vec3(-2.0, 0.0, 0.0), model);
  const RetinaSpec spec;
  const formats::Material& m = model->objects[0].parts[0].material;
  // Normal (-1, 0, 0) points at the light and at the eye: diffuse 1, specular 1.
  const Vec3 rgb = m.diffuse * m.color + m.specular * Vec3::Ones();
  const double expected = 0.2126 * rgb.x() + 0.7152 * rgb.y() + 0.0722 * rgb.z();
  EXPECT_NEAR(img.at(spec.width / 2), std::min(expected, 1.0), 1e-4);
  EXPECT_EQ(img.at(0), 0.0f) << "background is dark";
}

// A light off to the side: the diffuse term is the cosine to the light and the highlight the
// cosine between the mirrored light and the eye to the material's exponent (16 for the box).
TEST(Retina, AHighlightOffTheMirrorDirectionFallsOffAsThePhongPower) {
  const Vec3 light(-1.0, 0.6, 0.0);  // metres: in front of the face, to its left
  std::shared_ptr<const Model> model;
  const RetinaImage img = boxFace(light, model);
  const RetinaSpec spec;
  const int x = spec.width / 2;
  const Vec3 dir = pixelDirection(spec, x + 0.5, 0.5);
  const Vec3 point = static_cast<double>(img.depth[static_cast<std::size_t>(x)]) * dir;
  ASSERT_NEAR(point.x(), 0.96, 1e-4) << "the face 0.04 m in front of the box's centre";
  const Vec3 n(-1, 0, 0), l = (light - point).normalized();
  const double diffuse = n.dot(l), towards = (2 * diffuse * n - l).dot(-dir);
  const formats::Material& m = model->objects[0].parts[0].material;
  ASSERT_EQ(m.shininess, 16.0);
  ASSERT_GT(towards, 0.9);
  ASSERT_LT(towards, 0.99);
  const double highlight = std::pow(towards, m.shininess);  // about 0.5
  const Vec3 rgb = m.diffuse * diffuse * m.color + m.specular * highlight * Vec3::Ones();
  const double expected = 0.2126 * rgb.x() + 0.7152 * rgb.y() + 0.0722 * rgb.z();
  EXPECT_NEAR(img.at(x), std::min(expected, 1.0), 1e-5);
  // Neither no highlight nor one at its peak (or to another power) would give that grey.
  const double luminance = 0.2126 + 0.7152 + 0.0722;
  for (double other : {0.0, 1.0, std::pow(towards, 8.0), std::pow(towards, 32.0)})
    EXPECT_GT(std::abs(img.at(x) - (expected + m.specular * (other - highlight) * luminance)), 0.01)
        << "a highlight of " << other;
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

// Two eyes 0.1 m apart: rays that converge meet 2 m ahead (both parameters positive, the
// point where they cross); rays that diverge meet only behind both eyes (both negative),
// which stereo must not take for a match; parallel rays do not meet.
TEST(Stereo, NearestPointsOfTwoRaysAreAheadOnlyWhenTheRaysConverge) {
  const Vec3 left(0, 0.05, 0), right(0, -0.05, 0), target(2, 0, 0.3);
  double s = 0, t = 0;
  ASSERT_TRUE(nearestParameters(left, target - left, right, target - right, s, t));
  EXPECT_NEAR(s, 1.0, 1e-12);
  EXPECT_NEAR(t, 1.0, 1e-12);
  EXPECT_LT((triangulate(left, target - left, right, target - right) - target).norm(), 1e-12);
  const Vec3 behind(-2, 0, 0.3);  // the rays from each eye away from this point diverge
  ASSERT_TRUE(nearestParameters(left, left - behind, right, right - behind, s, t));
  EXPECT_LT(s, 0.0);
  EXPECT_LT(t, 0.0);
  EXPECT_FALSE(nearestParameters(left, Vec3::UnitX(), right, Vec3::UnitX(), s, t));
}

// The block matcher as first written, one shift at a time with every bound checked: the
// matcher sums all shifts of a pixel at once where no bound can be crossed, and must give
// exactly these disparities.
std::vector<float> referenceDisparity(const std::vector<float>& left,
                                      const std::vector<float>& right, int window, int maxShift,
                                      double threshold) {
  const int width = static_cast<int>(left.size()), half = window / 2;
  std::vector<float> out(left.size(), std::numeric_limits<float>::quiet_NaN());
  std::vector<double> cost(static_cast<std::size_t>(2 * maxShift + 1));
  for (int x = 0; x < width; ++x) {
    if (left[static_cast<std::size_t>(x)] <= threshold) continue;
    int best = -1;
    for (int s = -maxShift; s <= maxShift; ++s) {
      double sad = 0;
      int n = 0;
      for (int k = -half; k <= half; ++k) {
        const int xl = x + k, xr = x + k - s;
        if (xl < 0 || xl >= width || xr < 0 || xr >= width) continue;
        sad += std::abs(left[static_cast<std::size_t>(xl)] - right[static_cast<std::size_t>(xr)]);
        ++n;
      }
      const double c = n > half ? sad / n : std::numeric_limits<double>::infinity();
      cost[static_cast<std::size_t>(s + maxShift)] = c;
      if (best < 0 || c < cost[static_cast<std::size_t>(best)]) best = s + maxShift;
    }
    if (best <= 0 || best >= 2 * maxShift || !std::isfinite(cost[static_cast<std::size_t>(best)]))
      continue;
    const double a = cost[static_cast<std::size_t>(best - 1)],
                 b = cost[static_cast<std::size_t>(best)],
                 c = cost[static_cast<std::size_t>(best + 1)];
    const double curvature = a - 2 * b + c;
    if (!(curvature > 1e-6)) continue;
    double rival = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 2 * maxShift; ++k)
      if (std::abs(k - best) >= 2) rival = std::min(rival, cost[static_cast<std::size_t>(k)]);
    if (!(b < 0.8 * rival)) continue;
    out[static_cast<std::size_t>(x)] =
        static_cast<float>(best - maxShift + 0.5 * (a - c) / curvature);
  }
  return out;
}

// The matcher slides each shift's window sum from one pixel to the next where every grey
// level is 0 or at least 2^-26 (then the sums are exact) and adds each window afresh
// otherwise; both must give the reference's disparities: textured strips, strips with runs of
// background (so gaps between the pixels matched), and background of grey levels so small
// (1e-9) that sliding would round differently.
TEST(Retina, DisparityIsExactlyTheOneShiftAtATimeMatchers) {
  Rng rng(17);
  int matched = 0;
  for (int trial = 0; trial < 80; ++trial) {
    // A textured strip and the same shifted by a few pixels, with noise.
    const int width = 128, shift = static_cast<int>(rng.next() % 9) - 4;
    std::vector<float> base(width + 16), left(width), right(width);
    for (float& v : base) v = static_cast<float>(0.2 + 0.6 * rng.uniform());
    const int kind = trial % 4;  // 0 textured, 1 with background, 2 tiny background, 3 both
    if (kind > 0)
      for (int run = 0; run < 6; ++run) {
        const int from = static_cast<int>(rng.next() % base.size()),
                  length = 1 + static_cast<int>(rng.next() % 12);
        for (int x = from; x < std::min(from + length, static_cast<int>(base.size())); ++x)
          base[static_cast<std::size_t>(x)] =
              kind == 1 || (kind == 3 && run % 2 == 0)
                  ? 0.0f
                  : static_cast<float>(1e-9 * (1.0 + rng.uniform()));
      }
    for (int x = 0; x < width; ++x) {
      left[static_cast<std::size_t>(x)] = base[static_cast<std::size_t>(x + 8)];
      const float b = base[static_cast<std::size_t>(x + 8 + shift)];
      right[static_cast<std::size_t>(x)] =
          b > 0.1f ? b + static_cast<float>(0.02 * rng.normal()) : b;
    }
    const std::vector<float> ours = stripDisparity(left.data(), right.data(), width, 7, 32, 0.05);
    const std::vector<float> reference = referenceDisparity(left, right, 7, 32, 0.05);
    ASSERT_EQ(ours.size(), reference.size());
    for (std::size_t x = 0; x < ours.size(); ++x) {
      if (std::isnan(reference[x])) {
        EXPECT_TRUE(std::isnan(ours[x])) << "trial " << trial << ", x " << x;
      } else {
        EXPECT_EQ(ours[x], reference[x]) << "trial " << trial << ", x " << x;
        ++matched;
      }
    }
  }
  EXPECT_GT(matched, 2000) << "most pixels of textured strips match";
}

TEST(Retina, RaysInPacketsStreamsAndOneByOneAgree) {
  const auto model = world("cone", Vec3(1.0, 0.02, -0.1), Vec3(1, 2, 3));
  RetinaRenderer renderer(*model);
  const State state = makeState(*model);
  const auto scene = renderer.scene(state, {0});
  RetinaSpec spec;
  spec.width = 37;  // not a multiple of the packet size
  spec.height = 11;
  RetinaImage a;
  renderer.render(*scene, eyeAt(Vec3::Zero()), spec, 10.0, 0.0, nullptr, a, RayMode::Single);
  for (RayMode mode : {RayMode::Packet4, RayMode::Packet8, RayMode::Packet16, RayMode::Stream}) {
    RetinaImage b;
    renderer.render(*scene, eyeAt(Vec3::Zero()), spec, 10.0, 0.0, nullptr, b, mode);
    EXPECT_EQ(a.intensity, b.intensity) << rayModeName(mode);
    EXPECT_EQ(a.depth, b.depth) << rayModeName(mode);
  }
  int hit = 0;
  for (int i : a.instance) hit += i == 0 ? 1 : 0;
  EXPECT_GT(hit, 10);
}

// An image rendered again from the same view keeps its grey levels before noise and draws
// only new noise; any change to the view (the eye, the scene, the retina, the range, a window
// rendered into it) renders it again. Either way the pixels are those of a fresh render.
TEST(Retina, ARenderOfTheSameViewAgainHasAFreshRendersPixels) {
  const auto model = world("cone", Vec3(1.0, 0.02, -0.1), Vec3(1, 2, 3));
  RetinaRenderer renderer(*model);
  State state = makeState(*model);
  const auto scene = renderer.scene(state, {0});
  RetinaSpec spec;
  spec.width = 37;
  spec.height = 11;
  const Iso3 eye = eyeAt(Vec3::Zero());
  const auto fresh = [&](const RetinaRenderer::Scene& sc, const Iso3& e, const RetinaSpec& sp,
                         std::uint64_t seed) {
    RetinaImage img;
    Rng rng(seed);
    renderer.render(sc, e, sp, 10.0, 0.05, &rng, img);
    return img;
  };
  RetinaImage kept;
  Rng first(1), second(2);
  renderer.render(*scene, eye, spec, 10.0, 0.05, &first, kept);
  EXPECT_NE(kept.clean.scene, 0U);
  // Written after the render: a render of the same view leaves it, and so shows it kept
  // what it had rendered.
  kept.depth[0] = 123.0f;
  renderer.render(*scene, eye, spec, 10.0, 0.05, &second, kept);
  EXPECT_EQ(kept.depth[0], 123.0f) << "the same view is rendered again only for its noise";
  kept.depth[0] = fresh(*scene, eye, spec, 2).depth[0];
  const RetinaImage again = fresh(*scene, eye, spec, 2);
  EXPECT_EQ(kept.intensity, again.intensity) << "the same noise draws on the same grey levels";
  EXPECT_EQ(kept.depth, again.depth);
  EXPECT_NE(kept.intensity, fresh(*scene, eye, spec, 1).intensity) << "new noise";

  // A new scene with the cone moved, from the same eye.
  state.instances[0].partWorld[0].translate(Vec3(0.0, 0.05, 0.0));
  const auto moved = renderer.scene(state, {0});
  Rng third(3);
  renderer.render(*moved, eye, spec, 10.0, 0.05, &third, kept);
  EXPECT_EQ(kept.intensity, fresh(*moved, eye, spec, 3).intensity);
  EXPECT_EQ(kept.instance, fresh(*moved, eye, spec, 3).instance);
  // The eye turned by a microradian.
  Iso3 turned = eye;
  turned.rotate(Eigen::AngleAxisd(1e-6, Vec3::UnitZ()));
  Rng fourth(4);
  renderer.render(*moved, turned, spec, 10.0, 0.05, &fourth, kept);
  EXPECT_EQ(kept.depth, fresh(*moved, turned, spec, 4).depth);
  // A shorter range, then a wider retina of the same size.
  Rng fifth(5);
  renderer.render(*moved, turned, spec, 1.0, 0.05, &fifth, kept);
  EXPECT_TRUE(std::all_of(kept.depth.begin(), kept.depth.end(),
                          [](float d) { return !std::isfinite(d) || d <= 1.0f; }));
  RetinaSpec wider = spec;
  wider.fieldOfView = 1.2;
  Rng sixth(6);
  renderer.render(*moved, turned, wider, 10.0, 0.05, &sixth, kept);
  EXPECT_EQ(kept.intensity, fresh(*moved, turned, wider, 6).intensity);
  // A window rendered into it from elsewhere, then the whole view it held.
  Rng seventh(7), eighth(8);
  renderer.renderWindow(*moved, eyeAt(Vec3(0.0, 0.3, 0.0)), wider, 10, 20, 0, 11, 10.0, 0.05,
                        &seventh, kept);
  renderer.render(*moved, turned, wider, 10.0, 0.05, &eighth, kept);
  EXPECT_EQ(kept.intensity, fresh(*moved, turned, wider, 8).intensity);
  EXPECT_EQ(kept.depth, fresh(*moved, turned, wider, 8).depth);
}

TEST(Look, ClassifiesOnlyAFovealViewThatHoldsASilhouette) {
  Foveal f;
  PipelineSettings settings;
  f.mask.assign(static_cast<std::size_t>(settings.fovealColumns * settings.fovealRows), 0);
  std::fill_n(f.mask.begin(), settings.fovealRows / 2 - 1, 1);
  EXPECT_FALSE(recognisable(f, settings)) << "less than half a column of the view";
  f.mask[static_cast<std::size_t>(settings.fovealRows)] = 1;
  EXPECT_TRUE(recognisable(f, settings));

  // The sphere ahead fills its foveal view: it is classified (features extracted).
  const auto model = world("sphere", Vec3(1.5, 0, -0.06), Vec3(0, 0, 3));
  RetinaRenderer renderer(*model);
  const State state = makeState(*model);
  const auto scene = renderer.scene(state, {0});
  Rng rng(1);
  const Look atSphere = look(renderer, *scene, eyesOn(Vec3(1.5, 0, 0)), settings, 10.0, 0.02, rng,
                             [](const std::vector<Region>& r) { return r.empty() ? -1 : 0; });
  ASSERT_TRUE(atSphere.observation.has_value());
  EXPECT_TRUE(recognisable(atSphere.observation->fovea, settings));
  EXPECT_FALSE(atSphere.observation->features.empty());

  // Looking away from it into the dark, strong noise makes regions of a few pixels in the
  // strips; the saccade to one finds no silhouette, and nothing is classified.
  int attended = 0;
  for (int seed = 0; seed < 200; ++seed) {
    Rng noise(static_cast<std::uint64_t>(seed));
    const Look away = look(renderer, *scene, eyesOn(Vec3(0, 3, 0)), settings, 10.0, 0.06, noise,
                           [](const std::vector<Region>& r) { return r.empty() ? -1 : 0; });
    if (!away.observation) continue;
    ++attended;
    EXPECT_FALSE(recognisable(away.observation->fovea, settings)) << "seed " << seed;
    EXPECT_TRUE(away.observation->features.empty()) << "seed " << seed;
  }
  EXPECT_GT(attended, 10) << "looks at a speck of noise";
}

// The depth the features' sizes in metres come from: both eyes' foveal views of a sphere
// straight ahead measure how far its outline is (about its centre's distance, the limb) to a
// fraction of a percent, several times closer than the overview strips' disparity does;
// those of 64x64 images to about a percent, half the error of the images' own stereo. The
// point they triangulate (the percept's place) is as close, and its error estimate finer.
TEST(Look, FovealStereoMeasuresTheDepthOfTheRegionInFocus) {
  PipelineSettings settings, images;
  images.retina.width = images.retina.height = 64;
  for (const auto& [distance, retina] : std::vector<std::pair<double, PipelineSettings>>{
           {1.0, settings}, {2.0, settings}, {3.0, settings}, {2.0, images}}) {
    const auto model = world("sphere", Vec3(distance, 0, -0.06), Vec3(0, 0, 3));
    RetinaRenderer renderer(*model);
    const auto scene = renderer.scene(makeState(*model), {0});
    const Vec3 centre = makeState(*model).instances[0].bounds.center();
    double foveal = 0, overview = 0, place = 0, overviewPlace = 0, high = 0;
    int looks = 0, tighter = 0;
    for (int seed = 0; seed < 20; ++seed) {
      Rng rng(static_cast<std::uint64_t>(seed));
      const Look l = look(renderer, *scene, eyesOn(Vec3(distance, 0, 0)), retina, 10.0, 0.02, rng,
                          [](const std::vector<Region>& r) { return r.empty() ? -1 : 0; });
      ASSERT_TRUE(l.observation.has_value()) << distance << " m, seed " << seed;
      const Foveal& f = l.observation->fovea;
      // The foveal views match in 997 to 999 looks of 1,000 at these distances (strips);
      // the others keep the overview's depth.
      if (!f.stereoDepth) continue;
      const double truth = (Vec3(distance, 0, 0) - f.eye.translation()).norm();
      foveal += std::abs(f.depth - truth) / truth;
      overview += std::abs(l.observation->region.depth - truth) / truth;
      // The silhouette's centre triangulated, and the error of half a foveal pixel. Across
      // and along the line of sight; the light straight above leaves the sphere's underside
      // in shade below the threshold, so the silhouette's centre is a little high.
      const Vec3 off = f.stereoPosition - centre;
      place += off.head<2>().norm() / truth;
      overviewPlace += (l.observation->region.position - centre).head<2>().norm() / truth;
      high = std::max(high, std::abs(off.z()));
      EXPECT_GT(f.stereoError, 0.0);
      tighter += f.stereoError < l.observation->region.error ? 1 : 0;
      ++looks;
    }
    EXPECT_GE(looks, 18) << distance << " m, " << retina.describe() << ": looks matched";
    foveal /= looks;
    overview /= looks;
    // Images' regions have rows of pixels to match, strips' a few pixels; the images' window
    // frames the region with a wider margin than the strips' fine scan (fewer pixels on it).
    const bool strips = retina.retina.height == 1;
    EXPECT_LT(foveal, strips ? 0.01 : 0.015)
        << distance << " m, " << retina.describe() << ": mean error of the foveal depth, of range";
    EXPECT_LT(foveal, (strips ? 0.25 : 0.6) * overview)
        << distance << " m, " << retina.describe() << ": against the overview's " << overview;
    place /= looks;
    overviewPlace /= looks;
    EXPECT_LT(place, strips ? 0.01 : 0.015)
        << distance << " m, " << retina.describe() << ": mean error of the foveal position";
    EXPECT_LT(place, (strips ? 0.3 : 0.7) * overviewPlace)
        << distance << " m, " << retina.describe() << ": against the overview's " << overviewPlace;
    EXPECT_EQ(tighter, looks) << "half a foveal pixel is a finer error than half a strip's";
    EXPECT_LT(high, 0.035) << distance << " m: metres above or below the centre";
  }
  // Without foveal stereo the depth is the overview's.
  settings.fovealStereo = false;
  const auto model = world("sphere", Vec3(2.0, 0, -0.06), Vec3(0, 0, 3));
  RetinaRenderer renderer(*model);
  const auto scene = renderer.scene(makeState(*model), {0});
  Rng rng(3);
  const Look l = look(renderer, *scene, eyesOn(Vec3(2.0, 0, 0)), settings, 10.0, 0.02, rng,
                      [](const std::vector<Region>& r) { return r.empty() ? -1 : 0; });
  ASSERT_TRUE(l.observation.has_value());
  EXPECT_FALSE(l.observation->fovea.stereoDepth);
  EXPECT_DOUBLE_EQ(l.observation->fovea.depth, l.observation->region.depth);
}

}  // namespace
}  // namespace somod::runtime
