#include "document/kinematics.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace somod::modeler {

std::vector<double> initialActionValues(const formats::SmartObject& object) {
  std::vector<double> values;
  for (const formats::Action& a : object.actions) values.push_back(a.initial);
  return values;
}

Eigen::Isometry3d actionMotion(const formats::Action& action, double value) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  const double n = action.axis.norm();
  if (!(n > 0.0) || !std::isfinite(value)) return m;
  const Eigen::Vector3d axis = action.axis / n;
  if (action.type == formats::ActionType::Translation) {
    m.translation() = value * axis;
  } else {
    m.translate(action.pivot);
    m.rotate(Eigen::AngleAxisd(value, axis));
    m.translate(-action.pivot);
  }
  return m;
}

std::vector<Eigen::Isometry3d> partPlacements(const formats::SmartObject& object,
                                              const std::vector<double>& actionValues) {
  const std::size_t n = object.parts.size();
  std::vector<Eigen::Isometry3d> local(n);
  for (std::size_t i = 0; i < n; ++i) local[i] = object.parts[i].transform.isometry();
  for (std::size_t a = 0; a < object.actions.size(); ++a) {
    const formats::Action& action = object.actions[a];
    const double q = a < actionValues.size() ? actionValues[a] : action.initial;
    for (std::size_t i = 0; i < n; ++i)
      if (object.parts[i].name == action.part) local[i] = actionMotion(action, q) * local[i];
  }
  std::vector<int> parent(n, -1);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (i != j && !object.parts[i].parent.empty() &&
          object.parts[j].name == object.parts[i].parent)
        parent[i] = int(j);
  std::vector<Eigen::Isometry3d> placed(n, Eigen::Isometry3d::Identity());
  std::vector<int> state(n, 0);  // 0 unvisited, 1 in progress, 2 done
  std::function<void(std::size_t)> place = [&](std::size_t i) {
    if (state[i] == 2) return;
    state[i] = 1;
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    if (parent[i] >= 0 && state[std::size_t(parent[i])] != 1) {
      place(std::size_t(parent[i]));
      base = placed[std::size_t(parent[i])];
    }
    placed[i] = base * local[i];
    state[i] = 2;
  };
  for (std::size_t i = 0; i < n; ++i) place(i);
  return placed;
}

Eigen::Isometry3d parentPlacement(const formats::SmartObject& object,
                                  const std::vector<Eigen::Isometry3d>& placements, int part) {
  if (part < 0 || part >= int(object.parts.size())) return Eigen::Isometry3d::Identity();
  const std::string& parent = object.parts[std::size_t(part)].parent;
  for (std::size_t j = 0; j < object.parts.size() && j < placements.size(); ++j)
    if (int(j) != part && !parent.empty() && object.parts[j].name == parent) return placements[j];
  return Eigen::Isometry3d::Identity();
}

namespace {

/// For each move: action index, target, speed (all resolved); moves naming no action skip.
struct ResolvedMove {
  std::size_t action;
  double target;
  double speed;
};

std::vector<ResolvedMove> resolve(const formats::SmartObject& object,
                                  const formats::Command& command) {
  std::vector<ResolvedMove> out;
  for (const formats::CommandMove& m : command.moves) {
    for (std::size_t a = 0; a < object.actions.size(); ++a) {
      if (object.actions[a].name != m.action) continue;
      double target = m.to.value_or(object.actions[a].initial);
      for (const formats::CommandParameter& p : command.parameters)
        if (!m.toParameter.empty() && p.name == m.toParameter) target = p.defaultValue;
      const double speed = m.speed.value_or(object.actions[a].speed);
      out.push_back({a, target, speed > 0.0 ? speed : 1.0});
    }
  }
  return out;
}

}  // namespace

std::vector<double> commandValuesAt(const formats::SmartObject& object,
                                    const formats::Command& command,
                                    const std::vector<double>& start, double t) {
  std::vector<double> values = start;
  values.resize(object.actions.size(), 0.0);
  for (const ResolvedMove& m : resolve(object, command)) {
    const double from = m.action < start.size() ? start[m.action] : 0.0;
    const double step = std::min(std::abs(m.target - from), m.speed * std::max(t, 0.0));
    values[m.action] = from + (m.target >= from ? step : -step);
  }
  return values;
}

double commandDuration(const formats::SmartObject& object, const formats::Command& command,
                       const std::vector<double>& start) {
  double duration = 0.0;
  for (const ResolvedMove& m : resolve(object, command)) {
    const double from = m.action < start.size() ? start[m.action] : 0.0;
    duration = std::max(duration, std::abs(m.target - from) / m.speed);
  }
  return duration;
}

}  // namespace somod::modeler
