// How agents perceive: one interface, several implementations (the oracle here; the
// simulated retinas and the remote service elsewhere).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "somod/runtime/export.h"
#include "somod/runtime/random.h"
#include "somod/runtime/state.h"

namespace somod::runtime {

/// Fills an agent's percepts from the current world. perceive() is called for different
/// agents from several threads at once and must only read the model and state.
class SOMOD_RUNTIME_EXPORT Perceiver {
 public:
  virtual ~Perceiver();
  /// A short name for messages and traces ("oracle", "retina", ...).
  virtual std::string name() const = 0;
  /// What agent `agent` perceives now; rng is that agent's stream for this tick.
  virtual void perceive(const Model& model, const State& state, int agent, Rng& rng,
                        std::vector<Percept>& out) = 0;
  /// Whether one perception costs enough (rendering, tens of microseconds and more) for
  /// agents to be spread over threads; cheap perceivers run on the calling thread.
  virtual bool costly() const { return false; }
  /// Seconds spent in perceive() since the last call on extracting features and on
  /// classifying, summed over the threads that perceived (parts of a step's sense phase;
  /// zero for perceivers that do neither). Taking them starts the count again.
  struct StageSeconds {
    double features = 0.0, classify = 0.0;
  };
  virtual StageSeconds takeStageSeconds() { return {}; }
  /// Perception in two phases, for a tick whose saccades are shared out (the world's
  /// saccades_per_tick, docs/perception.md "Pacing"): prepare() looks without a saccade and
  /// says whether the agent wants one and when it last classified something (the longest
  /// waiting are served first); finish() then completes its perception, with the saccade
  /// when granted one. Both get a copy of the agent's stream for the tick. By default an
  /// agent wants none and finish() is perceive().
  struct Wish {
    bool saccade = false;
    double lastClassified = -1e300;  ///< seconds; very negative when nothing is remembered
  };
  virtual Wish prepare(const Model& model, const State& state, int agent, Rng rng) {
    (void)model, (void)state, (void)agent, (void)rng;
    return {};
  }
  virtual void finish(const Model& model, const State& state, int agent, Rng& rng, bool granted,
                      std::vector<Percept>& out) {
    (void)granted;
    perceive(model, state, agent, rng, out);
  }
};

/// The oracle: reads the true world, as Renault et al.'s id-buffer vision does. Every
/// perceptible object whose centre is within the agent's range and inside its eyes' field
/// of view is reported exactly: class, instance, true position, whole, confidence 1. It is
/// the upper bound that real perception is measured against.
class SOMOD_RUNTIME_EXPORT OraclePerceiver : public Perceiver {
 public:
  std::string name() const override { return "oracle"; }
  void perceive(const Model& model, const State& state, int agent, Rng& rng,
                std::vector<Percept>& out) override;
};

/// Where the agent's eyes are and where they look: the point between the eyes and the unit
/// gaze direction (both world), and each eye's position and line of sight.
struct EyePoses {
  Vec3 center = Vec3::Zero();
  Vec3 gaze = Vec3::UnitX();
  Vec3 left = Vec3::Zero(), right = Vec3::Zero();
  Vec3 leftDir = Vec3::UnitX(), rightDir = Vec3::UnitX();
  Iso3 head = Iso3::Identity();  ///< head frame: x along the gaze, y to the left, z up
};

/// The eyes of an agent now (head pan/tilt and vergence applied).
SOMOD_RUNTIME_EXPORT EyePoses eyePoses(const Model& model, const State& state, int agent);

}  // namespace somod::runtime
