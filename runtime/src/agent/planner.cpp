// Floor path planning: objects' footprints rasterised on a grid (OpenCV), inflated by the
// agent's radius, then A* with 8 neighbours and line-of-sight shortcuts.
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <queue>

#include "../state/internal.h"
#include "somod/runtime/kinematics.h"

namespace somod::runtime {

namespace {

constexpr double kCell = 0.05;            // metres per grid cell
constexpr double kMargin = 2.0;           // metres of free space planned around start and goal
constexpr int kMaxCells = 480;            // per side; larger regions use coarser cells
constexpr double kFloorClearance = 0.08;  // parts entirely below this height do not block, metres

struct Grid {
  double cell = kCell;
  double x0 = 0, y0 = 0;
  cv::Mat raw;      // CV_8U, 255 where an object stands
  cv::Mat blocked;  // raw inflated by the agent's radius
  cv::Point toCell(const Vec3& p) const {
    return {static_cast<int>(std::floor((p.x() - x0) / cell)),
            static_cast<int>(std::floor((p.y() - y0) / cell))};
  }
  Vec3 toWorld(const cv::Point& c) const {
    return {x0 + (c.x + 0.5) * cell, y0 + (c.y + 0.5) * cell, 0.0};
  }
  bool inside(const cv::Point& c) const {
    return c.x >= 0 && c.y >= 0 && c.x < blocked.cols && c.y < blocked.rows;
  }
  bool free(const cv::Point& c) const { return inside(c) && blocked.at<unsigned char>(c) == 0; }
};

void rasterise(const Model& model, const State& state, int agent, Grid& g, int ignoreInstance) {
  const double height = model.agents[static_cast<std::size_t>(agent)].body.spec.height;
  for (std::size_t i = 0; i < model.instances.size(); ++i) {
    if (static_cast<int>(i) == ignoreInstance) continue;
    const InstanceState& is = state.instances[i];
    const ObjectModel& om = model.objects[static_cast<std::size_t>(model.instances[i].object)];
    const Aabb& b = is.bounds;
    if (b.empty() || b.max.x() < g.x0 || b.max.y() < g.y0 ||
        b.min.x() > g.x0 + g.raw.cols * g.cell || b.min.y() > g.y0 + g.raw.rows * g.cell)
      continue;
    for (std::size_t p = 0; p < om.parts.size(); ++p) {
      const Aabb& local = om.parts[p].bounds;
      if (local.empty()) continue;
      std::vector<cv::Point> corners;
      double zMin = 1e9, zMax = -1e9;
      for (int k = 0; k < 8; ++k) {
        const Vec3 c((k & 1) ? local.max.x() : local.min.x(),
                     (k & 2) ? local.max.y() : local.min.y(),
                     (k & 4) ? local.max.z() : local.min.z());
        const Vec3 w = is.partWorld[p] * c;
        zMin = std::min(zMin, w.z());
        zMax = std::max(zMax, w.z());
        corners.emplace_back(static_cast<int>(std::lround((w.x() - g.x0) / g.cell)),
                             static_cast<int>(std::lround((w.y() - g.y0) / g.cell)));
      }
      if (zMax < kFloorClearance || zMin > height) continue;
      std::vector<cv::Point> hull;
      cv::convexHull(corners, hull);
      cv::fillConvexPoly(g.raw, hull, cv::Scalar(255));
    }
  }
}

// Other agents block the way but never make a goal unreachable (they move on): they go in
// after inflation, as discs of both radii.
void addAgents(const Model& model, const State& state, int agent, double radius, Grid& g) {
  for (std::size_t k = 0; k < state.agents.size(); ++k) {
    if (static_cast<int>(k) == agent) continue;
    const AgentState& o = state.agents[k];
    const double r = model.agents[k].body.spec.radius + radius;
    cv::circle(
        g.blocked,
        cv::Point(static_cast<int>((o.x - g.x0) / g.cell), static_cast<int>((o.y - g.y0) / g.cell)),
        static_cast<int>(std::ceil(r / g.cell)), cv::Scalar(255), cv::FILLED);
  }
}

bool lineFree(const Grid& g, const cv::Point& a, const cv::Point& b) {
  cv::LineIterator it(g.blocked, a, b, 8);
  for (int i = 0; i < it.count; ++i, ++it)
    if (**it != 0) return false;
  return true;
}

}  // namespace

std::vector<Vec3> planPath(const Model& model, const State& state, int agent, const Vec3& start,
                           const Vec3& goal, double radius, int ignoreInstance, std::string* why) {
  auto fail = [&](const char* reason) {
    if (why != nullptr) *why = reason;
    return std::vector<Vec3>();
  };
  Grid g;
  const double x0 = std::min(start.x(), goal.x()) - kMargin,
               x1 = std::max(start.x(), goal.x()) + kMargin;
  const double y0 = std::min(start.y(), goal.y()) - kMargin,
               y1 = std::max(start.y(), goal.y()) + kMargin;
  g.cell = std::max(kCell, std::max(x1 - x0, y1 - y0) / kMaxCells);
  g.x0 = x0;
  g.y0 = y0;
  const int cols = static_cast<int>(std::ceil((x1 - x0) / g.cell)),
            rows = static_cast<int>(std::ceil((y1 - y0) / g.cell));
  g.raw = cv::Mat::zeros(rows, cols, CV_8U);
  rasterise(model, state, agent, g, ignoreInstance);
  const int r = static_cast<int>(std::ceil(radius / g.cell));
  cv::dilate(g.raw, g.blocked,
             cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)));
  cv::Mat objectsOnly = g.blocked.clone();
  addAgents(model, state, agent, radius, g);
  const cv::Point s = g.toCell(start), t = g.toCell(goal);
  if (!g.inside(t) || g.raw.at<unsigned char>(t) != 0) return fail("the goal is inside an object");
  // Standing close to an object is allowed at both ends: clear what only inflation blocked.
  for (const cv::Point& end : {s, t}) {
    cv::Mat disk = cv::Mat::zeros(g.blocked.size(), CV_8U);
    cv::circle(disk, end, r, cv::Scalar(255), cv::FILLED);
    const cv::Mat onlyInflated = disk & (g.raw == 0);
    g.blocked.setTo(0, onlyInflated);
    objectsOnly.setTo(0, onlyInflated);
  }
  const auto freeOf = [&](const cv::Mat& blocked, const cv::Point& c) {
    return g.inside(c) && blocked.at<unsigned char>(c) == 0;
  };
  if (!freeOf(objectsOnly, s)) return fail("the agent is hemmed in where it stands");
  if (!freeOf(objectsOnly, t)) return fail("the goal is hemmed in by objects");

  const int n = rows * cols;
  std::vector<float> cost;
  std::vector<int> from;
  auto id = [&](const cv::Point& c) { return c.y * cols + c.x; };
  auto heuristic = [&](const cv::Point& c) {
    const float dx = static_cast<float>(std::abs(c.x - t.x)),
                dy = static_cast<float>(std::abs(c.y - t.y));
    return std::max(dx, dy) + 0.41421356f * std::min(dx, dy);
  };
  // A* from s to t on g.blocked.
  const auto search = [&] {
    cost.assign(static_cast<std::size_t>(n), 1e30f);
    from.assign(static_cast<std::size_t>(n), -1);
    using Item = std::pair<float, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    cost[static_cast<std::size_t>(id(s))] = 0;
    open.emplace(heuristic(s), id(s));
    while (!open.empty()) {
      const auto [f, current] = open.top();
      open.pop();
      const cv::Point c(current % cols, current / cols);
      if (c == t) return true;
      if (f - heuristic(c) > cost[static_cast<std::size_t>(current)] + 1e-3f) continue;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0) continue;
          const cv::Point nb(c.x + dx, c.y + dy);
          if (!g.free(nb)) continue;
          const float step = (dx != 0 && dy != 0) ? 1.41421356f : 1.0f;
          const float next = cost[static_cast<std::size_t>(current)] + step;
          if (next < cost[static_cast<std::size_t>(id(nb))]) {
            cost[static_cast<std::size_t>(id(nb))] = next;
            from[static_cast<std::size_t>(id(nb))] = current;
            open.emplace(next + heuristic(nb), id(nb));
          }
        }
    }
    return false;
  };
  bool found = search();  // s and t are free: the clearing above freed them of agents too
  if (!found && state.agents.size() > 1) {
    // Only other agents close the way (one walking off past the goal, say): they move on, so
    // the walk goes the way the objects leave, and waits or plans again if one is still there.
    g.blocked = objectsOnly;
    found = search();
  }
  if (!found) return fail("there is no way around the objects between them");
  std::vector<cv::Point> cells;
  for (int at = id(t); at >= 0; at = from[static_cast<std::size_t>(at)])
    cells.emplace_back(at % cols, at / cols);
  std::reverse(cells.begin(), cells.end());
  // Shortcuts: keep a cell only when the straight line past it would be blocked.
  std::vector<Vec3> path;
  std::size_t anchor = 0;
  for (std::size_t i = 2; i < cells.size(); ++i) {
    if (!lineFree(g, cells[anchor], cells[i])) {
      anchor = i - 1;
      path.push_back(g.toWorld(cells[anchor]));
    }
  }
  path.push_back(goal);
  return path;
}

}  // namespace somod::runtime
