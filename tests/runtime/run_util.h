// Helpers for scenario tests: compile a world, run it to the end, watch every tick.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "somod/runtime/compile.h"
#include "somod/runtime/output.h"
#include "somod/runtime/perceivers.h"
#include "somod/runtime/step.h"

namespace somod::test {

/// A compiled world and its run.
struct WorldRun {
  std::shared_ptr<const runtime::Model> model;
  runtime::State state;
  std::vector<runtime::Event> events;  ///< every event of the run
  std::string trace;                   ///< the JSON Lines trace

  bool hasEvent(const std::string& kind, const std::string& text = "") const {
    for (const runtime::Event& e : events)
      if (e.kind == kind && e.message.find(text) != std::string::npos) return true;
    return false;
  }
  std::string eventLog() const {
    std::string out;
    for (const runtime::Event& e : events)
      out += std::to_string(e.time) + " " + e.kind + ": " + e.message + "\n";
    return out;
  }
};

/// Compiles a world (path relative to samples/ or absolute) and runs it until every mission
/// ends or the tick limit, its agents perceiving with what `perceivers` makes of the model;
/// watch (if given) sees the state after every tick.
/// The oracle's percepts, then `edit` applied to them: a perceiver that errs in a given way
/// (sees only parts, takes one class for another, recognises nothing far off).
class EditedOracle : public runtime::Perceiver {
 public:
  using Edit = std::function<void(const runtime::Model&, const runtime::State&,
                                  std::vector<runtime::Percept>&)>;
  explicit EditedOracle(Edit edit) : edit_(std::move(edit)) {}
  std::string name() const override { return "edited-oracle"; }
  void perceive(const runtime::Model& model, const runtime::State& state, int agent,
                runtime::Rng& rng, std::vector<runtime::Percept>& out) override {
    oracle_.perceive(model, state, agent, rng, out);
    edit_(model, state, out);
  }

 private:
  Edit edit_;
  runtime::OraclePerceiver oracle_;
};

inline WorldRun runWorldWith(
    const std::string& path, std::uint64_t seed, std::int64_t maxTicks,
    const std::function<void(const WorldRun&)>& watch,
    const std::function<std::unique_ptr<runtime::Perceiver>(const runtime::Model&, std::string&)>&
        perceivers) {
  WorldRun run;
  const std::string file = path.front() == '/' ? path : std::string(SOMOD_SAMPLES_DIR) + "/" + path;
  runtime::CompileResult compiled = runtime::compileWorldFile(file);
  std::string problems;
  for (const formats::Diagnostic& d : compiled.diagnostics.items())
    problems += formats::formatDiagnostic(d) + "\n";
  EXPECT_TRUE(compiled.ok()) << problems;
  if (!compiled.ok()) return run;
  run.model = compiled.model;
  run.state = runtime::makeState(*run.model, seed);
  const std::unique_ptr<runtime::Perceiver> perceiver = perceivers(*run.model, problems);
  EXPECT_TRUE(perceiver != nullptr) << problems;
  if (!perceiver) return run;
  std::ostringstream trace;
  runtime::TraceWriter writer(trace);
  writer.write(*run.model, run.state);
  while (run.state.tick < maxTicks && !runtime::missionsEnded(run.state)) {
    runtime::step(*run.model, run.state, *perceiver);
    run.events.insert(run.events.end(), run.state.events.begin(), run.state.events.end());
    writer.write(*run.model, run.state);
    if (watch) watch(run);
  }
  run.trace = trace.str();
  return run;
}

/// Runs a world as runWorldWith does. Agents perceive with the oracle (the upper bound:
/// these tests are about reasoning and acting), or with `perceiver` ("retina", or "" for
/// each agent's own).
inline WorldRun runWorld(const std::string& path, std::uint64_t seed = 0,
                         std::int64_t maxTicks = 20000,
                         const std::function<void(const WorldRun&)>& watch = {},
                         const std::string& perceiver = "oracle") {
  return runWorldWith(path, seed, maxTicks, watch,
                      [&](const runtime::Model& model, std::string& problems) {
                        formats::Diagnostics unusable;
                        auto made = runtime::makePerceivers(model, perceiver, unusable);
                        for (const formats::Diagnostic& d : unusable.items())
                          problems += formats::formatDiagnostic(d) + "\n";
                        return made;
                      });
}

/// The instance of that name (fails the test when there is none).
inline int instance(const WorldRun& run, const std::string& name) {
  const int i = run.model->findInstance(name);
  EXPECT_GE(i, 0) << name;
  return i;
}

/// A variable's value by name.
inline formats::Value variable(const WorldRun& run, const std::string& inst,
                               const std::string& var) {
  const int i = instance(run, inst);
  const runtime::ObjectModel& om = run.model->objects[static_cast<std::size_t>(
      run.model->instances[static_cast<std::size_t>(i)].object)];
  for (std::size_t k = 0; k < om.variables.size(); ++k)
    if (om.variables[k].name == var)
      return run.state.instances[static_cast<std::size_t>(i)].variables[k];
  ADD_FAILURE() << "no variable " << var;
  return false;
}

/// World position and approach of a gesture's grasp site, now.
inline runtime::Vec3 gestureSite(const runtime::Model& model, const runtime::State& state, int inst,
                                 int gesture) {
  const runtime::InstanceModel& im = model.instances[static_cast<std::size_t>(inst)];
  const runtime::GestureModel& g = model.objects[static_cast<std::size_t>(im.object)]
                                       .gestures[static_cast<std::size_t>(gesture)];
  return state.instances[static_cast<std::size_t>(inst)]
             .partWorld[static_cast<std::size_t>(g.part)] *
         g.site;
}

}  // namespace somod::test
