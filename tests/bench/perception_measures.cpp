// Perception quality on the sample worlds (not speed): how often the grasp world's and the
// chair world's missions complete with real perception over random placements and why the
// others fail, how well parts are detected on the door's handle and the chair's legs, and how
// far stereo puts objects from where they are. Run by scripts/experiments; prints a table
// and, with --json, one JSON object.
//
//   perception_measures [--placements N] [--looks N] [--seed K] [--saccade-interval S]
//                       [--light F] [--noise SIGMA] [--retina 2d] [--run-seed K]
//                       [--clutter N] [--clutter-kind known|unknown] [--occlude]
//                       [--only WHAT[,WHAT]] [--failed-worlds DIR] [--json]
//   WHAT: parts, position, tracked (the percept of a look watched for 25 ticks more), grasp,
//   chair (all by default)
//   --saccade-interval, --light (a factor on the ambient level and every light's intensity)
//   --noise (every agent's retina noise) and --retina 2d (every agent's retinas 64 x 64
//   images, the shipped 2D model's) change the placements' worlds only.
//   --seed K draws the looks of parts and position from other random streams (K and K + 1
//   instead of 99 and 77): the same measure on looks no setting was tuned on.
//   --run-seed K runs placement i's world with seed i + 1 + K instead of i + 1: the same
//   placements with other retina noise and odometry (the spread of the placement measures).
//   --clutter N puts N boxes and prisms (known classes, no target of the mission) at random
//   on the grasp world's counter with the three targets; the chair world is left as it is.
//   --clutter-kind unknown makes them bottles and mugs instead, classes no shipped model knows.
//   --occlude sets the grasp world's targets back on the counter and puts a box before each,
//   between it and the agent's start.
//   --failed-worlds DIR writes each placement whose mission did not complete into DIR as a
//   world file (its seed set, its paths absolute): `somod run FILE --frames F` shows it.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "../runtime/look_util.h"
#include "measures.h"

namespace somod::runtime::measures {
namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

// Looks at a part from random places in front of it; counts looks that report it as a part
// of its instance (and the class the classifier gave), how often the whole/part flag is
// right for looks that found the instance, and how far the reported position is from the
// part's centre (metres) when it was found as the part.
nlohmann::json partDetection(const std::string& world, const std::string& object,
                             const std::vector<std::string>& parts, const Vec3& facing, int looks,
                             double minRange, double maxRange, std::uint64_t seed) {
  Glances g(world);
  const int instance = g.model->findInstance(object);
  int asPart = 0, seen = 0, ofInstance = 0, flagRight = 0, inView = 0, inViewAsPart = 0;
  std::vector<double> errors;
  std::map<std::string, int> classes;
  const auto isListed = [&](int part) {
    return part >= 0 &&
           std::find(parts.begin(), parts.end(),
                     g.object(instance).parts[static_cast<std::size_t>(part)].name) != parts.end();
  };
  for (int k = 0; k < looks; ++k) {
    Rng rng = Rng::stream(seed, k, 1);
    const int part = g.part(instance, parts[static_cast<std::size_t>(k) % parts.size()]);
    const Vec3 target = g.partCentre(instance, part);
    const double range = uniform(rng, minRange, maxRange),
                 angle = std::atan2(facing.y(), facing.x()) + uniform(rng, -0.8, 0.8);
    test::aim(*g.model, g.state, target + range * Vec3(std::cos(angle), std::sin(angle), 0),
              target);
    const RetinaPerceiver::Glance glance = g.retina().glance(*g.model, g.state, 0, rng, {});
    // Whether the part is what the eyes' line of sight meets (ground truth of the left
    // retina's middle pixel), or something in front of it hides it (a chair's seat over
    // its back legs, seen from above).
    const RetinaImage& left = glance.look.left;
    const std::size_t middle =
        static_cast<std::size_t>((left.height / 2) * left.width + left.width / 2);
    const bool visible = middle < left.part.size() && left.instance[middle] == instance &&
                         isListed(left.part[middle]);
    inView += visible ? 1 : 0;
    if (!glance.percept) continue;
    ++seen;
    const Percept& p = *glance.percept;
    if (p.instance == instance && glance.look.observation) {
      ++ofInstance;
      const bool onPart = isListed(glance.look.observation->truthPart);
      flagRight += p.whole != onPart ? 1 : 0;
    }
    if (!p.whole && p.instance == instance && isListed(p.part)) {
      ++asPart;
      inViewAsPart += visible ? 1 : 0;
      errors.push_back((p.position - g.partCentre(instance, p.part)).norm());
    }
    ++classes[p.classIndex >= 0 ? g.model->classes[static_cast<std::size_t>(p.classIndex)]
                                : "unknown"];
  }
  return {{"world", world},
          {"looks", looks},
          {"attended", seen},
          {"detected_as_part", asPart},
          {"rate", looks > 0 ? static_cast<double>(asPart) / looks : 0.0},
          {"in_view", inView},
          {"in_view_detected_as_part", inViewAsPart},
          {"rate_in_view", inView > 0 ? static_cast<double>(inViewAsPart) / inView : 0.0},
          {"found_instance", ofInstance},
          {"flag_accuracy", ofInstance > 0 ? static_cast<double>(flagRight) / ofInstance : 0.0},
          {"position_error_median_m", quantile(errors, 0.5)},
          {"position_error_p95_m", quantile(errors, 0.95)},
          {"classes", classes}};
}

// Looks at the grasp world's primitives from random places 0.6 to 3 m away; error of the
// stereo position of recognised whole objects relative to their range.
nlohmann::json positionError(int looks, std::uint64_t seed) {
  Glances g("grasp.world.json");
  std::vector<double> relative;
  for (int k = 0; k < looks; ++k) {
    Rng rng = Rng::stream(seed, k, 1);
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
  const auto within =
      std::count_if(relative.begin(), relative.end(), [](double r) { return r <= 0.05; });
  return {
      {"looks", looks},
      {"located", relative.size()},
      {"median", quantile(relative, 0.5)},
      {"p95", quantile(relative, 0.95)},
      {"within_5_percent", relative.empty() ? 0.0 : static_cast<double>(within) / relative.size()}};
}

// The same looks, but the agent then watches for `ticks` more ticks, stepping 1 cm a tick
// toward the target with its gaze nodding by up to 0.05 rad: the error of the percept its
// memory then holds of the target (perception.md, "The visual memory"), beside that of its
// first look's.
nlohmann::json trackedPosition(int looks, int ticks, std::uint64_t seed) {
  Glances g("grasp.world.json");
  Perceiver& perceiver = g.perceivers->of(0);
  std::vector<double> first, last, firstFloor, lastFloor, reported;
  int withinThree = 0;  // tracked percepts whose place is within three of their errors
  for (int k = 0; k < looks; ++k) {
    Rng rng = Rng::stream(seed, k, 1);
    const int instance = 1 + static_cast<int>(rng.next() % 3);  // cone, cylinder, sphere
    const Vec3 target = g.state.instances[static_cast<std::size_t>(instance)].bounds.center();
    const double range = uniform(rng, 0.6, 3.0), angle = M_PI + uniform(rng, -0.9, 0.9);
    std::vector<Percept> memory;
    const auto ofTarget = [&]() -> const Percept* {
      for (const Percept& p : memory)
        if (p.instance == instance && p.whole) return &p;
      return nullptr;
    };
    double relative = -1.0, floor = -1.0;
    for (int t = 0; t <= ticks; ++t) {
      const Vec3 from = target + (range - 0.01 * t) * Vec3(std::cos(angle), std::sin(angle), 0);
      test::aim(*g.model, g.state, from, target + Vec3(0, 0, uniform(rng, -0.05, 0.05) * range));
      g.state.tick = t;
      g.state.time = t * g.model->timeStep;
      g.state.agents[0].percepts = memory;
      Rng look = Rng::stream(seed, k * (ticks + 1) + t, 2);
      perceiver.perceive(*g.model, g.state, 0, look, memory);
      const Percept* p = ofTarget();
      const double eyeRange = (target - eyePoses(*g.model, g.state, 0).center).norm();
      relative = p ? (p->position - target).norm() / eyeRange : -1.0;
      floor = p ? (p->position - target).head<2>().norm() / eyeRange : -1.0;
      if (t == 0 && p) {
        first.push_back(relative);
        firstFloor.push_back(floor);
      }
      if (t == ticks && p) {
        reported.push_back(p->error / eyeRange);
        withinThree += (p->position - target).norm() <= 3.0 * p->error;
      }
    }
    if (relative >= 0.0) {
      last.push_back(relative);
      lastFloor.push_back(floor);
    }
  }
  const auto summary = [](const std::vector<double>& r, const std::vector<double>& onFloor) {
    const auto within = std::count_if(r.begin(), r.end(), [](double x) { return x <= 0.05; });
    return nlohmann::json{
        {"located", r.size()},
        {"median", quantile(r, 0.5)},
        {"p95", quantile(r, 0.95)},
        {"within_5_percent", r.empty() ? 0.0 : static_cast<double>(within) / r.size()},
        {"floor_median", quantile(onFloor, 0.5)},
        {"floor_p95", quantile(onFloor, 0.95)}};
  };
  return {{"looks", looks},
          {"ticks", ticks},
          {"first_look", summary(first, firstFloor)},
          {"tracked", summary(last, lastFloor)},
          {"reported_error_median", quantile(reported, 0.5)},
          {"within_three_errors",
           reported.empty() ? 0.0 : static_cast<double>(withinThree) / reported.size()}};
}

}  // namespace
}  // namespace somod::runtime::measures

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

// A number from the command line within [lo, hi]; `says` what is expected when it is not.
bool number(const char* text, double lo, double hi, const char* says, double& out) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(v >= lo && v <= hi)) {
    std::fprintf(stderr, "perception_measures: %s, got '%s'\n", says, text);
    return false;
  }
  out = v;
  return true;
}

int main(int argc, char** argv) {
  using namespace somod::runtime;
  using namespace somod::runtime::measures;
  int placements = 100, looks = 200, seed = -1;
  bool json = false;
  Conditions conditions;  // of the placements' worlds
  std::string only = "parts,position,tracked,grasp,chair";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--placements") && i + 1 < argc) {
      if (!count(argv[++i], placements)) return 2;
    } else if (!std::strcmp(argv[i], "--looks") && i + 1 < argc) {
      if (!count(argv[++i], looks)) return 2;
    } else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc) {
      if (!count(argv[++i], seed)) return 2;
    } else if (!std::strcmp(argv[i], "--saccade-interval") && i + 1 < argc) {
      if (!number(argv[++i], 0.0, 60.0, "--saccade-interval takes 0 to 60 seconds",
                  conditions.saccadeInterval))
        return 2;
    } else if (!std::strcmp(argv[i], "--light") && i + 1 < argc) {
      if (!number(argv[++i], 0.0, 4.0, "--light takes a factor of 0 to 4 on the lights",
                  conditions.light))
        return 2;
    } else if (!std::strcmp(argv[i], "--noise") && i + 1 < argc) {
      if (!number(argv[++i], 0.0, 0.5, "--noise takes a standard deviation of 0 to 0.5",
                  conditions.noise))
        return 2;
    } else if (!std::strcmp(argv[i], "--retina") && i + 1 < argc) {
      conditions.retina = argv[++i];
      if (conditions.retina != "1d" && conditions.retina != "2d") {
        std::fprintf(stderr,
                     "perception_measures: --retina takes 1d (as the worlds set) or 2d, not '%s'\n",
                     conditions.retina.c_str());
        return 2;
      }
      if (conditions.retina == "1d") conditions.retina.clear();
    } else if (!std::strcmp(argv[i], "--run-seed") && i + 1 < argc) {
      int runSeed = 0;
      if (!count(argv[++i], runSeed)) return 2;
      conditions.runSeed = static_cast<std::uint64_t>(runSeed);
    } else if (!std::strcmp(argv[i], "--clutter") && i + 1 < argc) {
      if (!count(argv[++i], conditions.clutter)) return 2;
      if (conditions.clutter > 12) {
        std::fprintf(stderr, "perception_measures: --clutter takes 0 to 12 objects, not %d\n",
                     conditions.clutter);
        return 2;
      }
    } else if (!std::strcmp(argv[i], "--clutter-kind") && i + 1 < argc) {
      const std::string kind = argv[++i];
      if (kind != "known" && kind != "unknown") {
        std::fprintf(stderr,
                     "perception_measures: --clutter-kind takes known (boxes and prisms) or "
                     "unknown (bottles and mugs), not '%s'\n",
                     kind.c_str());
        return 2;
      }
      conditions.unknownClutter = kind == "unknown";
    } else if (!std::strcmp(argv[i], "--occlude")) {
      conditions.occlude = true;
    } else if (!std::strcmp(argv[i], "--only") && i + 1 < argc) {
      only = argv[++i];
    } else if (!std::strcmp(argv[i], "--failed-worlds") && i + 1 < argc) {
      conditions.failedWorlds = argv[++i];
    } else if (!std::strcmp(argv[i], "--json")) {
      json = true;
    } else {
      std::fprintf(stderr,
                   "usage: perception_measures [--placements N] [--looks N] [--seed K] "
                   "[--saccade-interval S] [--light F] [--noise SIGMA] [--retina 1d|2d] "
                   "[--run-seed K] [--clutter N] [--clutter-kind known|unknown] [--occlude] "
                   "[--only parts,position,tracked,grasp,chair] [--failed-worlds DIR] "
                   "[--json]\n");
      return 2;
    }
  }
  const auto wanted = [&](const char* what) { return only.find(what) != std::string::npos; };
  try {
    nlohmann::json out;
    if (wanted("parts")) {
      out["door_handle"] = partDetection("door.world.json", "door", {"handle"}, Vec3(0, -1, 0),
                                         looks, 0.6, 2.5, seed < 0 ? 99 : seed);
      out["chair_legs"] =
          partDetection("chair.world.json", "chair", {"leg_fl", "leg_fr", "leg_bl", "leg_br"},
                        Vec3(-1, -0.5, 0), looks, 0.8, 3.0, seed < 0 ? 99 : seed);
    }
    if (wanted("position")) out["position"] = positionError(looks, seed < 0 ? 77 : seed + 1);
    if (wanted("tracked")) out["tracked"] = trackedPosition(looks, 25, seed < 0 ? 78 : seed + 2);
    for (const char* perceiver : {"retina", "oracle"}) {
      if (wanted("grasp"))
        out[std::string("grasp_") + perceiver] = graspPlacements(placements, perceiver, conditions);
      if (wanted("chair"))
        out[std::string("chair_") + perceiver] = chairPlacements(placements, perceiver, conditions);
    }
    if (json) {
      std::printf("%s\n", out.dump().c_str());
      return 0;
    }
    for (const char* key : {"door_handle", "chair_legs"}) {
      if (!out.contains(key)) continue;
      const auto& p = out[key];
      std::printf(
          "part detection, %-12s %3d of %3d looks found it as a part (%.1f%%), %d of the %d "
          "with it in the line of sight (%.1f%%); whole/part flag right in %.1f%% of %d looks at "
          "the instance; position error median %.3f m, p95 %.3f m; classes %s\n",
          key, p["detected_as_part"].get<int>(), looks, 100.0 * p["rate"].get<double>(),
          p["in_view_detected_as_part"].get<int>(), p["in_view"].get<int>(),
          100.0 * p["rate_in_view"].get<double>(), 100.0 * p["flag_accuracy"].get<double>(),
          p["found_instance"].get<int>(), p["position_error_median_m"].get<double>(),
          p["position_error_p95_m"].get<double>(), p["classes"].dump().c_str());
    }
    if (out.contains("position")) {
      const auto& p = out["position"];
      std::printf(
          "position from stereo, 0.6-3 m: %d of %d located; error/range median %.2f%%, p95 "
          "%.2f%%, %.1f%% within 5%%\n",
          p["located"].get<int>(), looks, 100 * p["median"].get<double>(),
          100 * p["p95"].get<double>(), 100 * p["within_5_percent"].get<double>());
    }
    if (out.contains("tracked")) {
      const auto& p = out["tracked"];
      for (const char* when : {"first_look", "tracked"})
        std::printf(
            "position %s, 0.6-3 m: %d of %d located; error/range median %.2f%%, p95 %.2f%%, "
            "%.1f%% within 5%%; on the floor median %.2f%%, p95 %.2f%%\n",
            std::strcmp(when, "tracked") ? "at the first look" : "after 25 ticks of watching",
            p[when]["located"].get<int>(), looks, 100 * p[when]["median"].get<double>(),
            100 * p[when]["p95"].get<double>(), 100 * p[when]["within_5_percent"].get<double>(),
            100 * p[when]["floor_median"].get<double>(), 100 * p[when]["floor_p95"].get<double>());
      std::printf(
          "its error estimate then: median %.2f%% of range; %.1f%% within three of theirs\n",
          100 * p["reported_error_median"].get<double>(),
          100 * p["within_three_errors"].get<double>());
    }
    for (const char* key : {"grasp_retina", "grasp_oracle", "chair_retina", "chair_oracle"}) {
      if (!out.contains(key)) continue;
      const auto& p = out[key];
      const int clutter = p["clutter"].get<int>();  // 0 for the chair world
      const bool occluders = p.value("occlude", false);
      const std::string cluttered =
          clutter > 0 || occluders
              ? "; " + std::to_string(clutter) + " pieces of " +
                    p["clutter_kind"].get<std::string>() + " clutter, " +
                    (occluders
                         ? std::to_string(p["occluders_placed"].get<int>()) + " occluding boxes, "
                         : "") +
                    std::to_string(p["targets_occluded_at_start"].get<int>()) +
                    " targets behind one at the start"
              : "";
      std::printf(
          "%s, %-6s %d random placements: %d completed (%.1f%%), %.1f s simulated on average; "
          "failures by cause %s; %d of %d looks misclassified %s, %d unknown%s\n",
          p["world"].get<std::string>().c_str(), p["perceiver"].get<std::string>().c_str(),
          placements, p["completed"].get<int>(), 100 * p["rate"].get<double>(),
          p["mean_seconds"].get<double>(), p["causes"].dump().c_str(),
          p["misclassified_looks"].get<int>(), p["looks"].get<int>(),
          p["misclassified_looks_by_class"].dump().c_str(), p["unknown_looks"].get<int>(),
          cluttered.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "perception_measures: %s\n", e.what());
    return 1;
  }
  return 0;
}
