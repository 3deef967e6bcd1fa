// Training views: each perceptible object alone, placed, lit and looked at at random; the
// perception pipeline turns each look into features.
#include <algorithm>
#include <cmath>
#include <set>

#include "foveal.h"
#include "somod/runtime/compile.h"
#include "somod/runtime/perception.h"
#include "somod/runtime/training.h"

namespace somod::runtime {

namespace {

double uniform(Rng& rng, double lo, double hi) {
  return lo + (hi - lo) * rng.uniform();
}

// Objects of one primitive part are shape classes: trained in many proportions.
// Stretch factors from 1/f to f, even on a log scale.
double factor(Rng& rng, double f) {
  return std::exp(uniform(rng, -std::log(f), std::log(f)));
}

Vec3 stretchFor(const ObjectModel& om, double f, Rng& rng) {
  const formats::SmartObject& def = *om.definition;
  if (f <= 1.0 || def.parts.size() != 1 ||
      def.parts[0].geometry.kind != formats::Geometry::Kind::Primitive)
    return Vec3::Ones();
  const formats::PrimitiveKind kind = def.parts[0].geometry.primitive;
  if (kind == formats::PrimitiveKind::Sphere) return Vec3::Constant(factor(rng, f));
  if (kind == formats::PrimitiveKind::Box)
    return Vec3(factor(rng, f), factor(rng, f), factor(rng, f));
  const double radial = factor(rng, f);
  return Vec3(radial, radial, factor(rng, f));
}

}  // namespace

std::vector<std::string> perceptibleClasses(const std::vector<ObjectModel>& objects) {
  std::set<std::string> names;
  for (const ObjectModel& o : objects)
    if (o.perceptible) names.insert(o.className);
  return {names.begin(), names.end()};
}

struct TrainingScenes::Impl {
  Model world;  // one instance of every object at the origin; each view shows one of them
  std::vector<int> perceptible;
  std::unique_ptr<RetinaRenderer> renderer;
  State base;
};

TrainingScenes::TrainingScenes(const std::vector<ObjectModel>& objects)
    : impl_(std::make_unique<Impl>()) {
  classes_ = perceptibleClasses(objects);
  impl_->world.objects = objects;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    InstanceModel im;
    im.name = objects[i].className;
    im.object = static_cast<int>(i);
    for (const formats::Variable& v : objects[i].variables)
      im.initialVariables.push_back(v.initial);
    impl_->world.instances.push_back(im);
    if (objects[i].perceptible) impl_->perceptible.push_back(static_cast<int>(i));
  }
  impl_->renderer = std::make_unique<RetinaRenderer>(impl_->world);
  impl_->base = makeState(impl_->world);
}

TrainingScenes::~TrainingScenes() = default;

Look TrainingScenes::look(int view, const TrainingOptions& options, std::uint64_t seed, int& label,
                          double& distance) const {
  const int instance = impl_->perceptible[static_cast<std::size_t>(
      view % static_cast<int>(impl_->perceptible.size()))];
  const ObjectModel& om = impl_->world.objects[static_cast<std::size_t>(instance)];
  label = static_cast<int>(std::find(classes_.begin(), classes_.end(), om.className) -
                           classes_.begin());
  Rng rng = Rng::stream(seed, view, 7);
  State state = impl_->base;
  InstanceState& is = state.instances[static_cast<std::size_t>(instance)];
  for (std::size_t a = 0; a < om.actions.size(); ++a)
    is.actions[a] = uniform(rng, om.actions[a].min, om.actions[a].max);
  Iso3 pose = Iso3::Identity();
  pose.translate(Vec3(0, 0, uniform(rng, 0.0, 1.1)));
  pose.rotate(Eigen::AngleAxisd(uniform(rng, 0, 2 * M_PI), Vec3::UnitZ()));
  partPoses(om, pose, is.actions, is.placed, is.partWorld);
  // Stretch the posed object in its own frame: pose * S * pose^-1.
  RetinaRenderer::SceneOptions scene;
  const Eigen::Affine3d stretch =
      pose * Eigen::Scaling(stretchFor(om, options.stretch, rng)) * pose.inverse();
  scene.stretch.push_back(stretch);
  Aabb bounds;
  for (std::size_t p = 0; p < om.parts.size(); ++p) {
    const Aabb& b = om.parts[p].bounds;
    for (int c = 0; c < 8; ++c)
      bounds.add(stretch * (is.partWorld[p] * Vec3((c & 1) ? b.max.x() : b.min.x(),
                                                   (c & 2) ? b.max.y() : b.min.y(),
                                                   (c & 4) ? b.max.z() : b.min.z())));
  }
  const int lights = 1 + static_cast<int>(rng.next() % 2);
  for (int l = 0; l < lights; ++l) {
    const double r = uniform(rng, 0, 3), a = uniform(rng, 0, 2 * M_PI);
    formats::Light light;
    light.position = Vec3(r * std::cos(a), r * std::sin(a), uniform(rng, 2.5, 3.5));
    light.intensity = uniform(rng, 0.7, 1.2) / std::sqrt(static_cast<double>(lights));
    scene.lights.push_back(light);
  }
  scene.ambient = uniform(rng, 0.3, 0.7);
  // Eyes at a random distance, height and direction, verged on the object's centre.
  const Vec3 centre = bounds.center();
  distance = uniform(rng, options.minDistance, options.maxDistance);
  const double around = uniform(rng, 0, 2 * M_PI);
  const Vec3 eye(centre.x() + distance * std::cos(around), centre.y() + distance * std::sin(around),
                 uniform(rng, 1.0, 1.75));
  const Vec3 target = centre + distance * Vec3(uniform(rng, -0.02, 0.02), uniform(rng, -0.02, 0.02),
                                               uniform(rng, -0.02, 0.02));
  const double baseline = uniform(rng, 0.06, 0.13);
  EyePoses eyes;
  eyes.head = detail::lookingAlong(eye, target - eye);
  eyes.center = eye;
  eyes.gaze = eyes.head.linear().col(0);
  eyes.left = eye + 0.5 * baseline * eyes.head.linear().col(1);
  eyes.right = eye - 0.5 * baseline * eyes.head.linear().col(1);
  eyes.leftDir = (target - eyes.left).normalized();
  eyes.rightDir = (target - eyes.right).normalized();
  const RetinaRenderer::ScenePtr s = impl_->renderer->scene(state, {instance}, &scene);
  Look out =
      runtime::look(*impl_->renderer, *s, eyes, options.pipeline, 8.0, options.noise, rng, {});
  if (out.observation && out.observation->truthInstance != instance) out.observation.reset();
  return out;
}

std::vector<TrainingView> renderViews(const std::vector<ObjectModel>& objects,
                                      const TrainingOptions& options, int views, std::uint64_t seed,
                                      const Progress& progress) {
  const TrainingScenes scenes(objects);
  std::size_t perceptible = 0;
  for (const ObjectModel& o : objects) perceptible += o.perceptible ? 1 : 0;
  const int total = views * static_cast<int>(perceptible);
  std::vector<TrainingView> out(static_cast<std::size_t>(std::max(total, 0)));
  int done = 0;
#pragma omp parallel for schedule(dynamic, 8)
  for (int v = 0; v < total; ++v) {
    TrainingView& tv = out[static_cast<std::size_t>(v)];
    const Look look = scenes.look(v, options, seed, tv.label, tv.distance);
    if (look.observation && !look.observation->features.empty()) {
      tv.features = look.observation->features;
    } else {
      tv.label = -1;
    }
#pragma omp atomic
    ++done;
    if (progress && v % 64 == 0) {
#pragma omp critical
      progress(static_cast<double>(done) / total, "rendering views");
    }
  }
  out.erase(
      std::remove_if(out.begin(), out.end(), [](const TrainingView& v) { return v.label < 0; }),
      out.end());
  return out;
}

}  // namespace somod::runtime
