// Part placements from action values, computed from the definitions: a part at rest sits at
// its transform T in its parent's frame; an action value q moves it to M(q) · T, where M(q)
// rotates by q (radians) about the action's axis through its pivot, or translates by
// q · axis (metres), both given in the parent frame (docs/format.md, "action").
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "somod/formats/object.h"

namespace somod::modeler {

/// The initial value of every action, by action index (metres or radians).
std::vector<double> initialActionValues(const formats::SmartObject& object);

/// The motion M(q) of one action, in its part's parent frame.
Eigen::Isometry3d actionMotion(const formats::Action& action, double value);

/// Object-frame placement of every part (by part index) for the given action values; parts
/// whose parent chain is broken or cyclic are placed as roots.
std::vector<Eigen::Isometry3d> partPlacements(const formats::SmartObject& object,
                                              const std::vector<double>& actionValues);

/// The object-frame placement of the parent frame of a part (identity for a root part).
Eigen::Isometry3d parentPlacement(const formats::SmartObject& object,
                                  const std::vector<Eigen::Isometry3d>& placements, int part);

/// Action values of a command played for t seconds from start values (by action index);
/// each move drives its action toward its target at its speed; parameters take defaults.
std::vector<double> commandValuesAt(const formats::SmartObject& object,
                                    const formats::Command& command,
                                    const std::vector<double>& start, double t);

/// Seconds until every move of the command has reached its target from start values.
double commandDuration(const formats::SmartObject& object, const formats::Command& command,
                       const std::vector<double>& start);

}  // namespace somod::modeler
