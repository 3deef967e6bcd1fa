// Internal: the spatial index of instances and the per-agent near lists.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "somod/runtime/model.h"
#include "somod/runtime/state.h"

namespace somod::runtime::detail {

/// Instances bucketed by the floor cells their bounds cover.
class SpatialGrid {
 public:
  void build(const State& state);
  /// Instances whose bounds touch the square around (x, y); sorted, unique.
  void query(double x, double y, double radius, std::vector<int>& out) const;

 private:
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

/// Refreshes an agent's near list from the grid.
void updateNear(const Model& model, State& state, const SpatialGrid& grid, int agent);

}  // namespace somod::runtime::detail
