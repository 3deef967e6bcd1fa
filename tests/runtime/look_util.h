// Placing an agent's eyes by hand, for perception tests and measures.
#pragma once

#include <algorithm>
#include <cmath>

#include "somod/runtime/model.h"
#include "somod/runtime/perceiver.h"
#include "somod/runtime/state.h"

namespace somod::runtime::test {

// Puts agent 0 with its eyes over `from` (floor position), looking at `target` with both
// eyes verged on it, and every instance in its near list.
inline void aim(const Model& model, State& state, const Vec3& from, const Vec3& target) {
  AgentState& a = state.agents[0];
  const formats::HeadSpec& h = model.agents[0].body.spec.head;
  a.yaw = std::atan2(target.y() - from.y(), target.x() - from.x());
  a.x = from.x() - h.forward * std::cos(a.yaw);
  a.y = from.y() - h.forward * std::sin(a.yaw);
  a.pan = 0;
  a.tilt = 0;
  const Vec3 d = target - eyePoses(model, state, 0).center;
  a.tilt = std::atan2(d.z(), d.head<2>().norm());
  a.vergence = 2.0 * std::atan(0.5 * h.baseline / d.norm());
  const Vec3 eye = eyePoses(model, state, 0).center;
  a.near.clear();
  for (std::size_t i = 0; i < state.instances.size(); ++i)
    a.near.emplace_back(static_cast<int>(i), (state.instances[i].bounds.center() - eye).norm());
  std::sort(a.near.begin(), a.near.end(),
            [](const auto& x, const auto& y) { return x.second < y.second; });
  a.percepts.clear();
}

}  // namespace somod::runtime::test
