// Perception quality on the sample worlds (not speed): how often the grasp world's missions
// complete with real perception over random placements, how well parts are detected on
// the door's handle and the chair's legs, and how far stereo puts objects from where they
// are. Run by scripts/bench; prints a table and, with --json, one JSON object.
//
//   perception_measures [--placements N] [--looks N] [--json]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "../runtime/look_util.h"
#include "somod/formats/io.h"
#include "somod/runtime/compile.h"
#include "somod/runtime/perceivers.h"
#include "somod/runtime/step.h"

namespace somod::runtime {
namespace {

const std::string kSamples = SOMOD_SAMPLES_DIR;

double uniform(Rng& rng, double lo, double hi) {
  return lo + (hi - lo) * rng.uniform();
}

struct Glances {
  std::shared_ptr<const Model> model;
  std::unique_ptr<AgentPerceivers> perceivers;
  State state;
  explicit Glances(const std::string& world) {
    const CompileResult r = compileWorldFile(kSamples + "/worlds/" + world);
    if (!r.ok()) throw std::runtime_error(world + " does not compile");
    model = r.model;
    formats::Diagnostics d;
    perceivers = makePerceivers(*model, "retina", d);
    if (!perceivers) throw std::runtime_error(world + ": no retina perceiver");
    state = makeState(*model);
  }
  const RetinaPerceiver& retina() const {
    return static_cast<const RetinaPerceiver&>(perceivers->of(0));
  }
  Vec3 partCentre(int instance, int part) const {
    const ObjectModel& om = model->objects[static_cast<std::size_t>(
        model->instances[static_cast<std::size_t>(instance)].object)];
    return om.parts[static_cast<std::size_t>(part)]
        .bounds
        .transformed(state.instances[static_cast<std::size_t>(instance)]
                         .partWorld[static_cast<std::size_t>(part)])
        .center();
  }
  int part(int instance, const std::string& name) const {
    const ObjectModel& om = model->objects[static_cast<std::size_t>(
        model->instances[static_cast<std::size_t>(instance)].object)];
    for (std::size_t p = 0; p < om.parts.size(); ++p)
      if (om.parts[p].name == name) return static_cast<int>(p);
    throw std::runtime_error("no part " + name);
  }
};

// Looks at a part from random places in front of it; counts looks that report it as a part
// of its instance (and the class the classifier gave).
nlohmann::json partDetection(const std::string& world, const std::string& object,
                             const std::vector<std::string>& parts, const Vec3& facing, int looks,
                             double minRange, double maxRange) {
  Glances g(world);
  const int instance = g.model->findInstance(object);
  int asPart = 0, seen = 0;
  std::map<std::string, int> classes;
  for (int k = 0; k < looks; ++k) {
    Rng rng = Rng::stream(99, k, 1);
    const int part = g.part(instance, parts[static_cast<std::size_t>(k) % parts.size()]);
    const Vec3 target = g.partCentre(instance, part);
    const double range = uniform(rng, minRange, maxRange),
                 angle = std::atan2(facing.y(), facing.x()) + uniform(rng, -0.8, 0.8);
    test::aim(*g.model, g.state, target + range * Vec3(std::cos(angle), std::sin(angle), 0),
              target);
    const RetinaPerceiver::Glance glance = g.retina().glance(*g.model, g.state, 0, rng, {});
    if (!glance.percept) continue;
    ++seen;
    const Percept& p = *glance.percept;
    const bool right =
        !p.whole && p.instance == instance && p.part >= 0 &&
        std::find(parts.begin(), parts.end(),
                  g.model
                      ->objects[static_cast<std::size_t>(
                          g.model->instances[static_cast<std::size_t>(instance)].object)]
                      .parts[static_cast<std::size_t>(p.part)]
                      .name) != parts.end();
    asPart += right ? 1 : 0;
    ++classes[p.classIndex >= 0 ? g.model->classes[static_cast<std::size_t>(p.classIndex)]
                                : "unknown"];
  }
  return {{"world", world},
          {"looks", looks},
          {"attended", seen},
          {"detected_as_part", asPart},
          {"rate", looks > 0 ? static_cast<double>(asPart) / looks : 0.0},
          {"classes", classes}};
}

// Looks at the grasp world's primitives from random places 0.6 to 3 m away; error of the
// stereo position of recognised whole objects relative to their range.
nlohmann::json positionError(int looks) {
  Glances g("grasp.world.json");
  std::vector<double> relative;
  for (int k = 0; k < looks; ++k) {
    Rng rng = Rng::stream(77, k, 1);
    const int instance = 1 + static_cast<int>(rng.next() % 3);  // cone, cylinder, sphere
    const Vec3 target = g.state.instances[static_cast<std::size_t>(instance)].bounds.center();
    const double range = uniform(rng, 0.6, 3.0), angle = M_PI + uniform(rng, -0.9, 0.9);
    test::aim(*g.model, g.state, target + range * Vec3(std::cos(angle), std::sin(angle), 0),
              target);
    const RetinaPerceiver::Glance glance = g.retina().glance(*g.model, g.state, 0, rng, {});
    if (!glance.percept || glance.percept->instance != instance) continue;
    const double eyeRange = (target - eyePoses(*g.model, g.state, 0).center).norm();
    relative.push_back((glance.percept->position - target).norm() / eyeRange);
  }
  std::sort(relative.begin(), relative.end());
  auto quantile = [&](double q) {
    return relative.empty() ? 0.0 : relative[static_cast<std::size_t>(q * (relative.size() - 1))];
  };
  const auto within =
      std::count_if(relative.begin(), relative.end(), [](double r) { return r <= 0.05; });
  return {
      {"looks", looks},
      {"located", relative.size()},
      {"median", quantile(0.5)},
      {"p95", quantile(0.95)},
      {"within_5_percent", relative.empty() ? 0.0 : static_cast<double>(within) / relative.size()}};
}

// The grasp world with its three primitives and the agent placed at random.
nlohmann::json graspPlacements(int placements, const std::string& perceiver) {
  formats::WorldRead read = formats::readWorldFile(kSamples + "/worlds/grasp.world.json");
  if (!read.ok()) throw std::runtime_error("grasp world does not read");
  int completed = 0;
  std::vector<int> failedSeeds;
  double ticks = 0;
  for (int seed = 0; seed < placements; ++seed) {
    formats::WorldSpec w = *read.world;
    Rng rng = Rng::stream(2024, seed, 3);
    std::vector<Vec3> placed;
    for (formats::ObjectInstance& o : w.objects) {
      if (o.name == "counter") continue;
      Vec3 at;
      do at = Vec3(uniform(rng, 1.2, 1.35), uniform(rng, -0.7, 0.7), 1.0);
      while (std::any_of(placed.begin(), placed.end(),
                         [&](const Vec3& p) { return (p - at).norm() < 0.2; }));
      placed.push_back(at);
      o.pose.translation = at;
      o.pose.rpy.z() = uniform(rng, -0.5, 0.5);  // radians; the front stays off the counter
    }
    w.agents[0].pose.translation = Vec3(uniform(rng, -1.5, 0.0), uniform(rng, -1.2, 1.2), 0.0);
    w.agents[0].pose.rpy.z() = uniform(rng, -M_PI / 2, M_PI / 2);
    w.seed = static_cast<std::uint64_t>(seed + 1);
    const CompileResult r = compileWorld(w);
    if (!r.ok())
      throw std::runtime_error(
          "placement " + std::to_string(seed) + " does not compile: " +
          (r.diagnostics.empty() ? "" : formats::formatDiagnostic(r.diagnostics.items()[0])));
    formats::Diagnostics d;
    const auto perceivers = makePerceivers(*r.model, perceiver, d);
    if (!perceivers) throw std::runtime_error("no perceiver " + perceiver);
    State state = makeState(*r.model);
    while (state.tick < 30000 && !missionsEnded(state)) step(*r.model, state, *perceivers);
    ticks += static_cast<double>(state.tick);
    if (state.agents[0].mission.status == MissionState::Status::Completed)
      ++completed;
    else
      failedSeeds.push_back(seed);
  }
  return {{"perceiver", perceiver},
          {"placements", placements},
          {"completed", completed},
          {"rate", placements > 0 ? static_cast<double>(completed) / placements : 0.0},
          {"mean_seconds", placements > 0 ? ticks / placements * read.world->timeStep : 0.0},
          {"failed_seeds", failedSeeds}};
}

}  // namespace
}  // namespace somod::runtime

// A count from the command line: a whole number from 0 to 100000.
bool count(const char* text, int& out) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < 0 || v > 100000) {
    std::fprintf(stderr, "perception_measures: '%s' is not a count from 0 to 100000\n", text);
    return false;
  }
  out = static_cast<int>(v);
  return true;
}

int main(int argc, char** argv) {
  using namespace somod::runtime;
  int placements = 100, looks = 200;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--placements") && i + 1 < argc) {
      if (!count(argv[++i], placements)) return 2;
    } else if (!std::strcmp(argv[i], "--looks") && i + 1 < argc) {
      if (!count(argv[++i], looks)) return 2;
    } else if (!std::strcmp(argv[i], "--json")) {
      json = true;
    } else {
      std::fprintf(stderr, "usage: perception_measures [--placements N] [--looks N] [--json]\n");
      return 2;
    }
  }
  try {
    nlohmann::json out;
    out["door_handle"] =
        partDetection("door.world.json", "door", {"handle"}, Vec3(-1, 0, 0), looks, 0.6, 2.5);
    out["chair_legs"] =
        partDetection("chair.world.json", "chair", {"leg_fl", "leg_fr", "leg_bl", "leg_br"},
                      Vec3(-1, -0.5, 0), looks, 0.8, 3.0);
    out["position"] = positionError(looks);
    out["grasp_retina"] = graspPlacements(placements, "retina");
    out["grasp_oracle"] = graspPlacements(placements, "oracle");
    if (json) {
      std::printf("%s\n", out.dump().c_str());
      return 0;
    }
    for (const char* key : {"door_handle", "chair_legs"})
      std::printf(
          "part detection, %-12s %3d of %3d looks found it as a part (%.1f%%); classes %s\n", key,
          out[key]["detected_as_part"].get<int>(), looks, 100.0 * out[key]["rate"].get<double>(),
          out[key]["classes"].dump().c_str());
    const auto& p = out["position"];
    std::printf(
        "position from stereo, 0.6-3 m: %d of %d located; error/range median %.2f%%, p95 %.2f%%, "
        "%.1f%% within 5%%\n",
        p["located"].get<int>(), looks, 100 * p["median"].get<double>(),
        100 * p["p95"].get<double>(), 100 * p["within_5_percent"].get<double>());
    for (const char* key : {"grasp_retina", "grasp_oracle"})
      std::printf(
          "grasp world, %-6s %d random placements: %d completed (%.1f%%), %.1f s simulated on "
          "average; failed seeds %s\n",
          out[key]["perceiver"].get<std::string>().c_str(), placements,
          out[key]["completed"].get<int>(), 100 * out[key]["rate"].get<double>(),
          out[key]["mean_seconds"].get<double>(), out[key]["failed_seeds"].dump().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "perception_measures: %s\n", e.what());
    return 1;
  }
  return 0;
}
