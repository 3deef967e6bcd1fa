// Near-object lists (the paper's section 6.1): per agent, the instances within its attention
// radius sorted by distance, found through a uniform grid and kept sorted incrementally.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "internal.h"
#include "near.h"
#include "somod/runtime/queries.h"

namespace somod::runtime::detail {

namespace {
constexpr double kCellSize = 2.0;  // metres
std::uint64_t key(int ix, int iy) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(ix)) << 32) |
         static_cast<std::uint32_t>(iy);
}
/// The grid cell of a coordinate, clamped so that far or non-finite values stay in range.
int cell(double v) {
  const double c = std::floor(v / kCellSize);
  return std::isnan(c) ? 0 : static_cast<int>(std::clamp(c, -1.0e6, 1.0e6));
}
}  // namespace

void SpatialGrid::build(const State& state) {
  cells_.clear();
  for (std::size_t i = 0; i < state.instances.size(); ++i) {
    const Aabb& b = state.instances[i].bounds;
    if (b.empty()) continue;
    const int x0 = cell(b.min.x()), x1 = cell(b.max.x());
    const int y0 = cell(b.min.y()), y1 = cell(b.max.y());
    for (int ix = x0; ix <= x1; ++ix)
      for (int iy = y0; iy <= y1; ++iy) cells_[key(ix, iy)].push_back(static_cast<int>(i));
  }
}

void SpatialGrid::query(double x, double y, double radius, std::vector<int>& out) const {
  out.clear();
  const int x0 = cell(x - radius), x1 = cell(x + radius);
  const int y0 = cell(y - radius), y1 = cell(y + radius);
  for (int ix = x0; ix <= x1; ++ix)
    for (int iy = y0; iy <= y1; ++iy) {
      const auto it = cells_.find(key(ix, iy));
      if (it != cells_.end()) out.insert(out.end(), it->second.begin(), it->second.end());
    }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

void updateNear(const Model& model, State& state, const SpatialGrid& grid, int agent) {
  AgentState& a = state.agents[static_cast<std::size_t>(agent)];
  const double range = model.agents[static_cast<std::size_t>(agent)].perception.range;
  std::vector<int> candidates;
  grid.query(a.x, a.y, range, candidates);
  // Keep last tick's order and insert the newcomers: the list is nearly sorted, so an
  // insertion sort costs about one pass.
  std::vector<std::pair<int, double>> next;
  next.reserve(candidates.size());
  for (const auto& [instance, old] : a.near) {
    (void)old;
    if (std::binary_search(candidates.begin(), candidates.end(), instance))
      next.emplace_back(instance, 0.0);
  }
  for (int c : candidates) {
    const bool known =
        std::any_of(next.begin(), next.end(), [c](const auto& e) { return e.first == c; });
    if (!known) next.emplace_back(c, 0.0);
  }
  const Vec3 here(a.x, a.y, 0.0);
  std::size_t kept = 0;
  for (auto& e : next) {
    e.second = floorDistance(state, e.first, here);
    if (e.second <= range) next[kept++] = e;
  }
  next.resize(kept);
  for (std::size_t i = 1; i < next.size(); ++i) {
    const auto item = next[i];
    std::size_t j = i;
    while (j > 0 && (next[j - 1].second > item.second ||
                     (next[j - 1].second == item.second && next[j - 1].first > item.first))) {
      next[j] = next[j - 1];
      --j;
    }
    next[j] = item;
  }
  a.near = std::move(next);
}

}  // namespace somod::runtime::detail
