// The placement experiments of perception_measures: the grasp world (section 7) and the chair
// world (Figure 11) run to the end of their missions from seeded random placements, each
// failure put down to one cause.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>

#include "bench_worlds.h"
#include "measures.h"
#include "somod/formats/io.h"

namespace somod::runtime::measures {
namespace {

constexpr std::int64_t kTickLimit = 30000;  // ticks: 600 simulated seconds

// The world's perceivers, counting for each look the class given against what is really
// there (the look is the one the real perceiver makes: same memory, same random draws).
class CountingPerceiver : public Perceiver {
 public:
  explicit CountingPerceiver(AgentPerceivers& inner) : inner_(inner) {}
  std::string name() const override { return inner_.name(); }
  bool costly() const override { return inner_.costly(); }
  void perceive(const Model& model, const State& state, int agent, Rng& rng,
                std::vector<Percept>& out) override {
    if (inner_.of(agent).name() == "retina") {
      const auto& retina = static_cast<const RetinaPerceiver&>(inner_.of(agent));
      const std::vector<Percept> memory = RetinaPerceiver::remembered(model, state, agent);
      Rng copy = rng;
      const RetinaPerceiver::Glance g = retina.glance(model, state, agent, copy, memory,
                                                      saccadeAllowed(model, state, agent, memory));
      const int seen = g.look.observation ? g.look.observation->truthInstance : -1;
      const ObjectModel* truth = seen >= 0
                                     ? &model.objects[static_cast<std::size_t>(
                                           model.instances[static_cast<std::size_t>(seen)].object)]
                                     : nullptr;
      if (g.percept && truth && truth->perceptible) {  // looks at objects perception knows
        ++looks;
        // The look's own class, and the percept's: that and the earlier looks' evidence.
        const int label = g.prediction.label;
        const int own =
            label >= 0
                ? model.classIndex(retina.classifier().classes()[static_cast<std::size_t>(label)])
                : -1;
        if (own < 0)
          ++unknown;
        else if (own != truth->classIndex)
          ++wrong[truth->classIndex];
        if (g.percept->classIndex < 0)
          ++unknownPercepts;
        else if (g.percept->classIndex != truth->classIndex)
          ++wrongPercepts;
      }
    }
    inner_.perceive(model, state, agent, rng, out);
  }
  int looks = 0, unknown = 0;
  std::map<int, int> wrong;  ///< looks at an object of this class classified as another
  int wrongPercepts = 0, unknownPercepts = 0;  ///< the looks' percepts, evidence fused

 private:
  AgentPerceivers& inner_;
};

bool has(const std::string& text, const char* what) {
  return text.find(what) != std::string::npos;
}

// Why agent 0's mission did not complete.
std::string cause(const Model& model, const State& state, const CountingPerceiver& counts) {
  const AgentState& a = state.agents[0];
  const MissionState& m = a.mission;
  const auto& tasks = model.agents[0].tasks;
  const StepModel* step =
      m.task < static_cast<int>(tasks.size()) &&
              m.step < static_cast<int>(tasks[static_cast<std::size_t>(m.task)].steps.size())
          ? &tasks[static_cast<std::size_t>(m.task)].steps[static_cast<std::size_t>(m.step)]
          : nullptr;
  const bool finding = step && step->kind == formats::MissionStep::Kind::Find;
  const std::string& f = m.failure;
  if (finding && (m.status == MissionState::Status::Running || has(f, "did not find"))) {
    const auto w = counts.wrong.find(step->classIndex);
    return w != counts.wrong.end() && w->second > 0 ? "misclassified" : "not found";
  }
  if (m.status == MissionState::Status::Running) return "timed out";
  if (has(f, "reach") || has(f, "cannot go") || has(f, "stuck") || has(f, "no way") ||
      has(f, "inside"))
    return "unreachable";
  return "grasp missed";
}

// Whether the instance agent 0's mission just found is of the class its task's find asked
// for (the latest find step of the task, up to the current one). A mission that completes
// on an object of another class (a bottle taken for the cylinder) has not done its task.
bool foundWhatWasAsked(const Model& model, const State& state, int target) {
  const MissionState& m = state.agents[0].mission;
  const auto& tasks = model.agents[0].tasks;
  if (m.task < 0 || m.task >= static_cast<int>(tasks.size())) return true;
  const auto& steps = tasks[static_cast<std::size_t>(m.task)].steps;
  for (int k = std::min(m.step, static_cast<int>(steps.size()) - 1); k >= 0; --k) {
    const StepModel& s = steps[static_cast<std::size_t>(k)];
    if (s.kind == formats::MissionStep::Kind::Find)
      return model.objectOf(target).classIndex == s.classIndex;
  }
  return true;
}

using Placer = std::function<void(formats::WorldSpec&, Rng&)>;

// Writes placement `seed`'s world into the folder conditions.failedWorlds, its paths made
// absolute (they are relative to the sample world's folder) so that it runs from there; the
// file's path, or the reason it could not be written.
std::string writeFailed(formats::WorldSpec w, const std::string& world, int seed,
                        const Conditions& conditions) {
  namespace fs = std::filesystem;
  const fs::path from = fs::path(kSamples) / "worlds";
  const auto absolute = [&](std::string& file) {
    if (!file.empty() && fs::path(file).is_relative())
      file = fs::weakly_canonical(from / file).string();
  };
  for (formats::ObjectInstance& o : w.objects) absolute(o.file);
  for (formats::AgentSpec& a : w.agents) {
    absolute(a.mission);
    absolute(a.perception.model);
  }
  const std::string stem = world.substr(0, world.find('.'));
  const fs::path out = fs::path(conditions.failedWorlds) /
                       (stem + "-placement" + std::to_string(seed) + "-run-seed" +
                        std::to_string(conditions.runSeed) + ".world.json");
  std::error_code error;
  fs::create_directories(conditions.failedWorlds, error);
  const formats::Diagnostics d = formats::saveWorld(w, out.string());
  return d.hasErrors() ? "not written: " + formats::formatDiagnostic(d.items()[0]) : out.string();
}

// Whether an object is one of the pieces of clutter (or the occluders) graspPlacements() adds.
bool isClutter(const formats::ObjectInstance& o) {
  return o.name.rfind("clutter", 0) == 0 || o.name.rfind("occluder", 0) == 0;
}

// How many of the world's objects other than the counter and the clutter have a piece of
// clutter between them and agent 0's start, in plan: nearer to the agent, and its centre
// within 0.13 m (the two objects' half widths) of the line of sight. A rough count of the
// targets that start partly hidden; the eyes look down from 1.6 m, and the agent moves.
int occludedAtStart(const formats::WorldSpec& w) {
  const auto plan = [](const Vec3& v) { return Eigen::Vector2d(v.x(), v.y()); };
  const Eigen::Vector2d eye = plan(w.agents[0].pose.translation);
  int hidden = 0;
  for (const formats::ObjectInstance& t : w.objects) {
    if (t.name == "counter" || isClutter(t)) continue;
    const Eigen::Vector2d to = plan(t.pose.translation) - eye;
    const Eigen::Vector2d u = to.normalized();
    hidden +=
        std::any_of(w.objects.begin(), w.objects.end(), [&](const formats::ObjectInstance& c) {
          if (!isClutter(c)) return false;
          const Eigen::Vector2d d = plan(c.pose.translation) - eye;
          const double along = d.dot(u), across = std::abs(d.x() * u.y() - d.y() * u.x());
          return along > 0 && along < to.norm() && across < 0.13;
        });
  }
  return hidden;
}

// One box for each target, drawn last: 0.2 to 0.3 m before it on the line, in plan, from
// the target to agent 0's start, its wide face (0.12 m across, 0.16 m tall) to the agent,
// on the counter, 0.2 m from every other object and 0.1 m at least beside the target's line
// of approach (the arm reaches past it); a target with no such place in 100 draws gets none.
void addOccluders(formats::WorldSpec& w, Rng& rng, std::vector<Vec3>& placed,
                  const std::function<bool(const Vec3&)>& apart,
                  const std::function<bool(const Vec3&, double)>& offCounter) {
  const Vec3 start = w.agents[0].pose.translation;
  std::vector<formats::ObjectInstance> boxes;
  for (const formats::ObjectInstance& t : w.objects) {
    if (t.name == "counter" || isClutter(t)) continue;
    const Vec3 target = t.pose.translation;
    Vec3 toAgent = start - target;
    toAgent.z() = 0;
    toAgent.normalize();
    const double yaw = std::atan2(-toAgent.y(), -toAgent.x());  // its front to the agent
    const Vec3 approach(std::cos(t.pose.rpy.z()), std::sin(t.pose.rpy.z()), 0.0);
    for (int tries = 0; tries < 100; ++tries) {
      const Vec3 at = target + uniform(rng, 0.2, 0.3) * toAgent;  // metres
      const Vec3 off = at - target;
      const double beside = std::abs(approach.x() * off.y() - approach.y() * off.x());
      if (at.x() < 1.15 || at.x() > 1.85 || std::abs(at.y()) > 0.72 || beside < 0.1 || !apart(at) ||
          !offCounter(at, yaw))
        continue;
      placed.push_back(at);
      formats::ObjectInstance o;
      o.name = "occluder" + std::to_string(boxes.size() + 1);
      o.file = "../objects/box.smobj";
      o.pose.translation = at;
      o.pose.rpy.z() = yaw;
      boxes.push_back(std::move(o));
      break;
    }
  }
  for (formats::ObjectInstance& o : boxes) w.objects.push_back(std::move(o));
}

nlohmann::json run(const std::string& world, int placements, const std::string& perceiver,
                   const Conditions& conditions, std::uint64_t key, const Placer& place) {
  formats::WorldRead read = formats::readWorldFile(kSamples + "/worlds/" + world);
  if (!read.ok()) throw std::runtime_error(world + " does not read");
  int completed = 0, looks = 0, unknown = 0, wrong = 0, wrongPercepts = 0, unknownPercepts = 0,
      occluded = 0, placedClutter = 0, placedOccluders = 0;
  std::map<std::string, int> wrongByClass;  // looks at an object of this class taken for another
  double ticks = 0;
  std::map<std::string, int> causes{{"misclassified", 0}, {"not found", 0}, {"unreachable", 0},
                                    {"grasp missed", 0},  {"timed out", 0}, {"wrong object", 0}};
  nlohmann::json failed = nlohmann::json::array();
  nlohmann::json seconds = nlohmann::json::array();  // each placement's, simulated
  for (int seed = 0; seed < placements; ++seed) {
    Rng rng = Rng::stream(key, seed, 3);
    std::shared_ptr<const Model> model;
    formats::WorldSpec w;
    std::string error;                                          // the last attempt's first error
    for (int attempt = 0; attempt < 20 && !model; ++attempt) {  // redraw what cannot compile
      w = *read.world;
      place(w, rng);
      for (formats::AgentSpec& a : w.agents) {
        a.perception.saccadeInterval = conditions.saccadeInterval;
        if (conditions.noise >= 0) a.perception.noise = conditions.noise;
        if (conditions.retina == "2d") bench::asShipped2D(a.perception);
      }
      w.ambient *= conditions.light;
      for (formats::Light& l : w.lights) l.intensity *= conditions.light;
      w.seed = static_cast<std::uint64_t>(seed + 1) + conditions.runSeed;
      const CompileResult compiled = compileWorld(w);
      model = compiled.model;
      if (!compiled.diagnostics.items().empty())
        error = formats::formatDiagnostic(compiled.diagnostics.items()[0]);
    }
    if (!model)
      throw std::runtime_error(world + ": placement " + std::to_string(seed) +
                               " never compiles: " + error);
    if (conditions.clutter > 0 || conditions.occlude) {
      occluded += occludedAtStart(w);
      for (const formats::ObjectInstance& o : w.objects) {
        placedClutter += o.name.rfind("clutter", 0) == 0;
        placedOccluders += o.name.rfind("occluder", 0) == 0;
      }
    }
    formats::Diagnostics d;
    const auto perceivers = makePerceivers(*model, perceiver, d);
    if (!perceivers) throw std::runtime_error("no perceiver " + perceiver);
    CountingPerceiver counting(*perceivers);
    State state = makeState(*model);
    int lastTarget = -1;
    bool wrongObject = false;  // a find took an object of another class for the one asked
    while (state.tick < kTickLimit && !missionsEnded(state)) {
      step(*model, state, counting);
      const int target = state.agents[0].mission.target;
      if (target == lastTarget) continue;
      lastTarget = target;
      if (target >= 0 && !foundWhatWasAsked(*model, state, target)) wrongObject = true;
    }
    ticks += static_cast<double>(state.tick);
    seconds.push_back(static_cast<double>(state.tick) * read.world->timeStep);
    looks += counting.looks;
    unknown += counting.unknown;
    wrongPercepts += counting.wrongPercepts;
    unknownPercepts += counting.unknownPercepts;
    for (const auto& [cls, n] : counting.wrong) {
      wrong += n;
      wrongByClass[model->classes[static_cast<std::size_t>(cls)]] += n;
    }
    if (state.agents[0].mission.status == MissionState::Status::Completed && !wrongObject) {
      ++completed;
      continue;
    }
    const std::string why = wrongObject ? "wrong object" : cause(*model, state, counting);
    ++causes[why];
    failed.push_back(
        {{"seed", seed}, {"cause", why}, {"failure", state.agents[0].mission.failure}});
    if (!conditions.failedWorlds.empty())
      failed.back()["world_file"] = writeFailed(w, world, seed, conditions);
  }
  const double n = std::max(placements, 1);
  return {{"world", world},
          {"perceiver", perceiver},
          {"placements", placements},
          {"completed", completed},
          {"rate", completed / n},
          {"mean_seconds", ticks / n * read.world->timeStep},
          {"seconds", seconds},
          {"causes", causes},
          {"failed", failed},
          {"looks", looks},
          {"misclassified_looks", wrong},
          {"misclassified_looks_by_class", wrongByClass},
          {"unknown_looks", unknown},
          {"misclassified_percepts", wrongPercepts},
          {"unknown_percepts", unknownPercepts},
          {"saccade_interval_s", conditions.saccadeInterval},
          {"light", conditions.light},
          {"noise", conditions.noise},
          {"retina", conditions.retina.empty() ? "as set" : conditions.retina},
          {"run_seed", conditions.runSeed},
          {"clutter", conditions.clutter},
          {"clutter_kind", conditions.unknownClutter ? "unknown" : "known"},
          {"occlude", conditions.occlude},
          {"occluders_placed", placedOccluders},
          {"clutter_placed", placedClutter},  // over all placements: a full counter takes fewer
          {"targets_occluded_at_start", occluded}};
}

}  // namespace

nlohmann::json graspPlacements(int placements, const std::string& perceiver,
                               const Conditions& conditions) {
  return run(
      "grasp.world.json", placements, perceiver, conditions, 2024,
      [&conditions](formats::WorldSpec& w, Rng& rng) {
        std::vector<Vec3> placed;
        const auto apart = [&](const Vec3& at) {
          return std::none_of(placed.begin(), placed.end(),
                              [&](const Vec3& p) { return (p - at).norm() < 0.2; });
        };
        // With occluders, the targets stand 0.15 to 0.25 m farther back (x 1.35 to 1.45 m)
        // and turn less (their place to stand, 0.45 m before them, stays off the counter),
        // leaving room before them; the same draws.
        const auto setBack = [&](Vec3 at) {
          if (conditions.occlude) at.x() = 1.35 + (at.x() - 1.2) * (0.1 / 0.15);
          return at;
        };
        for (formats::ObjectInstance& o : w.objects) {
          if (o.name == "counter") continue;
          Vec3 at;
          do at = setBack(Vec3(uniform(rng, 1.2, 1.35), uniform(rng, -0.7, 0.7), 1.0));  // metres
          while (!apart(at));
          placed.push_back(at);
          o.pose.translation = at;
          // Radians; the front stays off the counter.
          o.pose.rpy.z() = uniform(rng, -0.5, 0.5) * (conditions.occlude ? 0.6 : 1.0);
        }
        w.agents[0].pose.translation = Vec3(uniform(rng, -1.5, 0.0), uniform(rng, -1.2, 1.2), 0.0);
        w.agents[0].pose.rpy.z() = uniform(rng, -M_PI / 2, M_PI / 2);
        // Drawn after everything else, so that the placements without clutter stay the same.
        // The counter's top is x 1.1 to 1.9 m, y -0.8 to 0.8 m, at z 1.0 m. A box's and a
        // prism's place to stand ("front") is 0.45 m before it and must be off the counter
        // (the world would not compile), so each is turned until it is: one in the middle of
        // the counter faces its back.
        const auto offCounter = [](const Vec3& at, double yaw) {
          const double x = at.x() - 0.45 * std::cos(yaw), y = at.y() - 0.45 * std::sin(yaw);
          return x < 1.05 || x > 1.95 || std::abs(y) > 0.85;  // metres, with 5 cm to spare
        };
        for (int k = 0; k < conditions.clutter; ++k) {
          formats::ObjectInstance o;
          o.name = "clutter" + std::to_string(k + 1);
          o.file = conditions.unknownClutter
                       ? (k % 2 ? "../objects/mug.smobj" : "../objects/bottle.smobj")
                       : (k % 2 ? "../objects/prism.smobj" : "../objects/box.smobj");
          Vec3 at;
          double yaw = 0;
          bool found = false;
          for (int tries = 0; tries < 1000 && !found; ++tries) {
            at = Vec3(uniform(rng, 1.15, 1.85), uniform(rng, -0.72, 0.72), 1.0);
            yaw = uniform(rng, -M_PI, M_PI);
            found = apart(at) && offCounter(at, yaw);
          }
          if (!found) break;  // the counter is full
          placed.push_back(at);
          o.pose.translation = at;
          o.pose.rpy.z() = yaw;
          w.objects.push_back(std::move(o));
        }
        if (conditions.occlude) addOccluders(w, rng, placed, apart, offCounter);
      });
}

nlohmann::json chairPlacements(int placements, const std::string& perceiver,
                               const Conditions& conditions) {
  Conditions asSet = conditions;
  asSet.clutter = 0;  // the chair world stands on the floor: no counter to clutter
  return run(
      "chair.world.json", placements, perceiver, asSet, 2025, [](formats::WorldSpec& w, Rng& rng) {
        // The chair anywhere 1.6 to 3.2 m ahead of the robot, turned any way (radians).
        w.objects[0].pose.translation = Vec3(uniform(rng, 0.6, 2.2), uniform(rng, -1.2, 1.2), 0.0);
        w.objects[0].pose.rpy.z() = uniform(rng, -M_PI, M_PI);
        w.agents[0].pose.translation = Vec3(-1.0, uniform(rng, -0.5, 0.5), 0.0);
        w.agents[0].pose.rpy.z() = uniform(rng, -M_PI / 2, M_PI / 2);
      });
}

}  // namespace somod::runtime::measures
