// Shared pieces of perception_measures: a sample world with its retina perceivers, and the
// placement experiments (measures_placements.cpp).
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "somod/runtime/compile.h"
#include "somod/runtime/perceivers.h"
#include "somod/runtime/step.h"

namespace somod::runtime::measures {

inline const std::string kSamples = SOMOD_SAMPLES_DIR;

inline double uniform(Rng& rng, double lo, double hi) {
  return lo + (hi - lo) * rng.uniform();
}

/// A sample world compiled, its agents' perceivers, and a state to aim the eyes in.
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
  const ObjectModel& object(int instance) const {
    return model->objects[static_cast<std::size_t>(
        model->instances[static_cast<std::size_t>(instance)].object)];
  }
  /// World centre of a part's bounds, metres.
  Vec3 partCentre(int instance, int part) const {
    return object(instance)
        .parts[static_cast<std::size_t>(part)]
        .bounds
        .transformed(state.instances[static_cast<std::size_t>(instance)]
                         .partWorld[static_cast<std::size_t>(part)])
        .center();
  }
  int part(int instance, const std::string& name) const {
    const int p = object(instance).findPart(name);
    if (p < 0) throw std::runtime_error("no part " + name);
    return p;
  }
};

/// What the placements' worlds are run under, beyond where things are placed.
struct Conditions {
  double saccadeInterval = 0.0;  ///< seconds, every agent's (perception.md, "Pacing")
  double light = 1.0;            ///< factor on the world's ambient level and lights' intensities
  double noise = -1.0;           ///< every agent's retina noise (standard deviation); < 0: as set
  /// "2d": every agent's retinas made 64 x 64 images (the shipped 2D model's); empty: as set.
  std::string retina;
  /// Placement i's world runs with seed i + 1 + runSeed: the same placements with other
  /// retina noise and odometry draws.
  std::uint64_t runSeed = 0;
  /// Boxes and prisms (classes the models know, no mission's target) put at random on the
  /// grasp world's counter, in turn, beside, before and behind the three targets.
  int clutter = 0;
  /// Whether the clutter is of classes the models know (boxes and prisms) or of classes no
  /// shipped model knows (bottles and mugs, samples/objects): false / true.
  bool unknownClutter = false;
  /// A box before each target, between it and the agent's start, the targets set back on
  /// the counter to make room (graspPlacements()).
  bool occlude = false;
  /// When not empty: a folder that each placement whose mission did not complete is written
  /// into as a world file (paths made absolute), to run again with `somod run`.
  std::string failedWorlds;
};

/// The grasp world (section 7) with its cone, cylinder and sphere and the agent placed and
/// turned at random, `placements` seeded runs with `perceiver` ("retina" or "oracle"):
/// completions, simulated seconds, and each failure's cause (misclassified, not found,
/// unreachable, grasp missed, timed out), plus the share of looks classified wrongly.
nlohmann::json graspPlacements(int placements, const std::string& perceiver,
                               const Conditions& conditions = {});

/// The chair world (Figure 11): the chair and the robot placed and turned at random.
nlohmann::json chairPlacements(int placements, const std::string& perceiver,
                               const Conditions& conditions = {});

}  // namespace somod::runtime::measures
