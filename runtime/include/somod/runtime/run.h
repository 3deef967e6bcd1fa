// A run of a compiled world: the shared immutable model, the run state and the perceiver,
// advanced tick by tick. The unit that programs embedding somod (the C API, the Python
// module) hold; the CLI's `somod run` does the same by hand.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "somod/formats/diagnostics.h"
#include "somod/runtime/export.h"
#include "somod/runtime/model.h"
#include "somod/runtime/perceiver.h"
#include "somod/runtime/state.h"

namespace somod::runtime {

/// The names of the perceivers this build can make, in a stable order.
SOMOD_RUNTIME_EXPORT std::vector<std::string> perceiverNames();

/// The name of an instance; "" for -1.
SOMOD_RUNTIME_EXPORT const std::string& instanceName(const Model& model, int instance);
/// The name of a part of an instance; "" when either is -1.
SOMOD_RUNTIME_EXPORT const std::string& partName(const Model& model, int instance, int part);
/// The task an agent's mission is on; null when there is none (no mission, or it ended).
SOMOD_RUNTIME_EXPORT const TaskModel* currentTask(const Model& model, const State& state,
                                                  int agent);
/// The behaviour an agent runs (the one it claimed); "" when none.
SOMOD_RUNTIME_EXPORT const std::string& runningBehaviour(const Model& model, const State& state,
                                                         int agent);
/// Where the palm centre of an agent's arm is now, world, metres.
SOMOD_RUNTIME_EXPORT Vec3 palmPosition(const Model& model, const State& state, int agent, int arm);

/// A world being run. The model is shared (several runs may use one); the state and the
/// perceiver belong to the run. Not safe for concurrent use from several threads.
class SOMOD_RUNTIME_EXPORT Run {
 public:
  /// Starts a run: a fresh state (seed 0 takes the world's seed) and the perceiver named by
  /// `perceiver`, or, when it is empty, the one every agent's perception settings name.
  /// Returns null, with an error in diagnostics, when the model is null or the perceiver
  /// is not in this build.
  static std::unique_ptr<Run> start(std::shared_ptr<const Model> model, std::uint64_t seed,
                                    const std::string& perceiver,
                                    formats::Diagnostics& diagnostics);

  /// Advances one tick (model().timeStep seconds).
  void step();
  /// Whether every agent's mission has ended (completed, failed, or there was none).
  bool missionsEnded() const;

  /// The compiled world.
  const Model& model() const { return *model_; }
  /// The shared pointer to the compiled world.
  const std::shared_ptr<const Model>& sharedModel() const { return model_; }
  /// The state as it is now.
  const State& state() const { return state_; }
  /// The name of the perceiver every agent uses.
  std::string perceiverName() const { return perceiver_->name(); }
  /// The perceiver of the run (per agent: an AgentPerceivers), e.g. to show what an agent's
  /// retinas see; perceiving through it does not change the run.
  const Perceiver& perceiver() const { return *perceiver_; }

 private:
  Run(std::shared_ptr<const Model> model, State state, std::unique_ptr<Perceiver> perceiver);

  std::shared_ptr<const Model> model_;
  State state_;
  std::unique_ptr<Perceiver> perceiver_;
};

}  // namespace somod::runtime
