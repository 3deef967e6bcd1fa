// Checks only a compiled world can answer: whether the places agents must stand on are
// inside objects (unreachable), and whether agents start inside objects.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "compile_internal.h"
#include "somod/runtime/state.h"

namespace somod::runtime::detail {

namespace {

constexpr double kFloorClearance = 0.08;  // parts entirely below this do not block walking, metres
constexpr double kCell = 1.0;             // metres: the side of a floor cell of Footprints
constexpr double kMaxCells = 4096;        // a part over more cells is checked for every point

// Every part's footprint on the floor, bucketed in cells of kCell, so that a point is tested
// against the parts over its cell only: a world of 1,000 agents at 4,000 instances spent
// about a second of its compile testing each of its points against every part.
class Footprints {
 public:
  Footprints(const Model& model, const State& state) : model_(model) {
    for (std::size_t i = 0; i < model.instances.size(); ++i) {
      const ObjectModel& om = model.objects[static_cast<std::size_t>(model.instances[i].object)];
      for (std::size_t p = 0; p < om.parts.size(); ++p) {
        const Aabb& local = om.parts[p].bounds;
        if (local.empty()) continue;
        const Iso3& world = state.instances[i].partWorld[p];
        const Part part{local.transformed(world),
                        world.inverse(),
                        local,
                        std::abs((world.linear().transpose() * Vec3::UnitZ()).z()) > 0.999,
                        i,
                        p};
        const int index = static_cast<int>(parts_.size());
        parts_.push_back(part);
        const double x0 = cell(part.box.min.x()), x1 = cell(part.box.max.x());
        const double y0 = cell(part.box.min.y()), y1 = cell(part.box.max.y());
        if ((x1 - x0 + 1) * (y1 - y0 + 1) > kMaxCells) {
          everywhere_.push_back(index);
          continue;
        }
        for (double x = x0; x <= x1; ++x)
          for (double y = y0; y <= y1; ++y) cells_[key(x, y)].push_back(index);
      }
    }
  }

  // The part whose footprint contains the floor point, as "counter.top": the first in the
  // order of the instances and their parts, as a test of every part would find.
  std::string obstacleAt(const Vec3& point, double height) const {
    int first = -1;
    const auto test = [&](int index) {
      if (first >= 0 && index >= first) return;
      if (inside(parts_[static_cast<std::size_t>(index)], point, height)) first = index;
    };
    if (const auto found = cells_.find(key(cell(point.x()), cell(point.y())));
        found != cells_.end())
      for (int index : found->second) test(index);
    for (int index : everywhere_) test(index);
    if (first < 0) return "";
    const Part& part = parts_[static_cast<std::size_t>(first)];
    const ObjectModel& om =
        model_.objects[static_cast<std::size_t>(model_.instances[part.instance].object)];
    return model_.instances[part.instance].name + "." + om.parts[part.part].name;
  }

 private:
  struct Part {
    Aabb box;      // in the world
    Iso3 inverse;  // world to the part's frame
    Aabb local;
    bool upright;
    std::size_t instance, part;
  };

  // A cell's index along one axis, clamped so that any coordinate has one (NaN, which is
  // inside nothing, cell 0).
  static double cell(double v) {
    return std::isnan(v) ? 0.0 : std::clamp(std::floor(v / kCell), -1e9, 1e9);
  }
  static std::uint64_t key(double x, double y) {
    const auto bits = [](double v) {
      return static_cast<std::uint64_t>(static_cast<std::int64_t>(v)) & 0xFFFFFFFFu;
    };
    return bits(x) << 32 | bits(y);
  }

  static bool inside(const Part& part, const Vec3& point, double height) {
    const Aabb& b = part.box;
    if (b.max.z() < kFloorClearance || b.min.z() > height) return false;
    // Only upright parts are tested exactly, in their own (oriented) box seen from above; a
    // tilted part by its world box.
    if (!part.upright)
      return point.x() > b.min.x() && point.x() < b.max.x() && point.y() > b.min.y() &&
             point.y() < b.max.y();
    const Vec3 q =
        part.inverse *
        Vec3(point.x(), point.y(), 0.5 * (std::max(b.min.z(), 0.0) + std::min(b.max.z(), height)));
    return q.x() > part.local.min.x() && q.x() < part.local.max.x() && q.y() > part.local.min.y() &&
           q.y() < part.local.max.y();
  }

  const Model& model_;
  std::vector<Part> parts_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
  std::vector<int> everywhere_;
};

}  // namespace

void checkReachability(const Model& model, WorldReporter& report) {
  const State state = makeState(model);
  const Footprints footprints(model, state);
  double height = 1.8;
  for (const AgentModel& a : model.agents) height = std::max(height, a.body.spec.height);
  for (std::size_t i = 0; i < model.instances.size(); ++i) {
    const ObjectModel& om = model.objects[static_cast<std::size_t>(model.instances[i].object)];
    for (std::size_t p = 0; p < om.positions.size(); ++p) {
      if (om.positions[p].part >= 0) continue;  // moves with its part: checked when used
      const Vec3 at = (model.instances[i].pose * om.positions[p].pose).translation();
      const std::string inside = footprints.obstacleAt(at, height);
      if (!inside.empty())
        report.error("/objects/" + std::to_string(i) + "/pose", "unreachable",
                     "position '" + om.positions[p].name + "' of " + model.instances[i].name +
                         " is inside " + inside + ": no agent can stand there");
    }
  }
  for (std::size_t k = 0; k < model.places.size(); ++k) {
    const std::string inside = footprints.obstacleAt(model.places[k].position, height);
    if (!inside.empty())
      report.error("/places/" + std::to_string(k) + "/position", "unreachable",
                   "place '" + model.places[k].name + "' is inside " + inside);
  }
  for (std::size_t k = 0; k < model.agents.size(); ++k) {
    for (const TaskModel& t : model.agents[k].tasks)
      for (const StepModel& s : t.steps) {
        if (s.kind != formats::MissionStep::Kind::Goto || !s.place.empty()) continue;
        const std::string inside = footprints.obstacleAt(s.point, model.agents[k].body.spec.height);
        if (!inside.empty())
          report.error("/agents/" + std::to_string(k) + "/mission", "unreachable",
                       "task '" + t.name + "' goes to a point inside " + inside);
      }
    const std::string inside =
        footprints.obstacleAt(model.agents[k].start, model.agents[k].body.spec.height);
    if (!inside.empty())
      report.error("/agents/" + std::to_string(k) + "/pose", "unreachable",
                   "agent '" + model.agents[k].name + "' starts inside " + inside);
  }
}

}  // namespace somod::runtime::detail
