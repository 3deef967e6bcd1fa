// Smart object queries: which instances could serve a purpose, and why the others cannot.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "somod/runtime/export.h"
#include "somod/runtime/model.h"
#include "somod/runtime/state.h"

namespace somod::runtime {

/// What is sought. Empty strings match anything.
struct InstanceQuery {
  std::string className;
  std::string tag;
  std::string behaviour;     ///< must exist, its precondition hold and capacity be free
  Vec3 from = Vec3::Zero();  ///< world point distances are measured from (x, y)
  double radius = std::numeric_limits<double>::infinity();  ///< metres
  int agent = -1;  ///< asking agent (it does not count against capacity)
};

/// One instance considered by a query.
struct QueryCandidate {
  int instance = -1;
  double distance = 0.0;  ///< metres from the query point to the instance's bounds
  bool accepted = false;
  std::string reason;  ///< why it was rejected
};

/// Every instance of the class (all instances when no class is given), nearest first, each
/// accepted or rejected with the reason.
SOMOD_RUNTIME_EXPORT std::vector<QueryCandidate> queryInstances(const Model& model,
                                                                const State& state,
                                                                const InstanceQuery& query);

/// Why agent may not start behaviour on instance now ("" when it may): precondition,
/// capacity, or the agent already running something.
SOMOD_RUNTIME_EXPORT std::string claimRefusal(const Model& model, const State& state, int agent,
                                              int instance, int behaviour);

/// Whether a condition holds for an instance's variables.
SOMOD_RUNTIME_EXPORT bool evaluate(const CondModel& condition, const std::vector<Value>& variables);

/// Distance on the floor from a point to an instance's bounds, metres.
SOMOD_RUNTIME_EXPORT double floorDistance(const State& state, int instance, const Vec3& from);

}  // namespace somod::runtime
