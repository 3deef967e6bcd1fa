// The perceivers a world's agents use: the simulated retinas with a trained classifier, and
// the choice of perceiver per agent from the world file.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "somod/formats/diagnostics.h"
#include "somod/runtime/classifier.h"
#include "somod/runtime/export.h"
#include "somod/runtime/perceiver.h"
#include "somod/runtime/retina.h"

namespace somod::runtime {

/// Perception through the agent's own eyes (the paper's section 6.1). Each tick an agent
/// renders its near objects into both retinas, finds candidate regions, attends one (the
/// one it knows least about), saccades to it, classifies its foveal view with the trained
/// model, localises it by stereo and maps the class index to the smart object there. What
/// it saw stays in its percepts for a while (`memory`, 2.5 s by default), refreshed whenever
/// it is in view; a region is classified again `refresh` seconds (1 s) after it last was. An
/// agent with a `saccade_interval` waits that long after a look that classified a region
/// before its next saccade (saccadeAllowed()).
class SOMOD_RUNTIME_EXPORT RetinaPerceiver : public Perceiver {
 public:
  /// The classifier must have been trained with the retina of the agents it serves
  /// (checkPerceptionModel()).
  RetinaPerceiver(const Model& model, std::shared_ptr<const PerceptionModel> classifier);
  ~RetinaPerceiver() override;
  std::string name() const override { return "retina"; }
  bool costly() const override { return true; }
  void perceive(const Model& model, const State& state, int agent, Rng& rng,
                std::vector<Percept>& out) override;
  StageSeconds takeStageSeconds() override;
  Wish prepare(const Model& model, const State& state, int agent, Rng rng) override;
  void finish(const Model& model, const State& state, int agent, Rng& rng, bool granted,
              std::vector<Percept>& out) override;
  /// One look of an agent given what it remembers: the retinas, the regions, the region
  /// attended and, when one was, the percept it gave (classIndex -1 when not recognised).
  /// With `saccade` false it attends no region (perceive() passes saccadeAllowed()).
  struct Glance {
    Look look;
    Prediction prediction;
    std::optional<Percept> percept;
    /// The percept's place is the foveal views' (a whole object, foveal stereo), not that of
    /// the attended region, look.regions[look.focus].
    bool fovealPlace = false;
    /// The percept of the memory the glance was made with that the look's place matched (its
    /// class evidence taken in, and its place when the glance is remembered), -1 for none.
    int prior = -1;
    /// With no saccade allowed: the region attention would have attended, -1 when none.
    int wanted = -1;
    /// For each region of look.regions, 1 where attention passed over it as a speck of noise
    /// that no overview of the ticks before showed (perception.md, "Specks of noise"); empty
    /// for 2D retinas.
    std::vector<char> passedOver;
  };
  Glance glance(const Model& model, const State& state, int agent, Rng& rng,
                const std::vector<Percept>& memory, bool saccade = true) const;
  const PerceptionModel& classifier() const { return *classifier_; }
  /// The percepts an agent remembers now: those seen within its perception's `memory`, what
  /// its next look starts from.
  static std::vector<Percept> remembered(const Model& model, const State& state, int agent);
  const RetinaRenderer& renderer() const { return renderer_; }

 private:
  // Ties a percept to an instance and maybe a part: `piece` when the eyes saw a piece of a
  // larger shape, `width` the region's width in metres.
  void associate(const Model& model, const State& state, const AgentState& a, Percept& p,
                 bool piece, double width) const;
  // What the agent knows after a look: `memory` refreshed by the look's regions, with the
  // look's percept.
  void remember(const State& state, const Vec3& eye, const Glance& g,
                std::vector<Percept>& out) const;
  // The scene an agent's eyes see: its near instances ray-traced where their parts are. An
  // agent's last one is kept (scenes_, one per agent) and traced again while neither the list
  // nor a pose in it has changed, as most ticks' near objects stand still.
  std::shared_ptr<const RetinaRenderer::Scene> sceneFor(const State& state, int agent,
                                                        const std::vector<int>& instances) const;
  struct View;  // an agent's eyes and the scene they see this tick
  View viewOf(const Model& model, const State& state, int agent) const;
  Glance glance(const Model& model, const State& state, int agent, const View& view, Rng& rng,
                const std::vector<Percept>& memory, bool saccade) const;
  // The region the agent knows least (unknown first, else classified longest ago), or -1
  // when every region in view was classified within its perception's `refresh`; the regions
  // `skip` marks are left out. `eye`: the left eye's place, which the regions' stereo errors
  // are along rays from.
  int leastKnown(const Model& model, const State& state, int agent, const Vec3& eye,
                 const std::vector<Percept>& memory, const std::vector<Region>& regions,
                 const std::vector<char>& skip) const;
  // 1 for each region of the agent's overview this tick that may be a speck of noise
  // (mayBeNoise()) and that none of its overviews of the two ticks before showed
  // (perception.md, "Specks of noise"); the overview's narrow regions are kept for the next
  // ticks'.
  std::vector<char> unconfirmedSpecks(const Model& model, const State& state, int agent,
                                      const EyePoses& eyes, const Look& look) const;
  // Saccades to g.look's region `focus` (none when -1), classifies it and makes its percept.
  void attendRegion(const Model& model, const State& state, int agent, const View& view, Rng& rng,
                    int focus, const std::vector<Percept>& memory, Glance& g) const;
  // An agent's look buffers, kept from one tick to the next (an overview into them allocates
  // nothing): taken for a glance, given back once the glance is remembered.
  Look takeLook(int agent) const;
  void keepLook(int agent, Look&& look) const;
  struct Prepared;
  struct SceneSlot;
  RetinaRenderer renderer_;
  std::vector<std::unique_ptr<SceneSlot>> scenes_;
  std::shared_ptr<const PerceptionModel> classifier_;
  std::vector<int> classMap_;  ///< classifier label to Model::classes index (-1: not in the world)
  // Nanoseconds of feature extraction and classification since takeStageSeconds(), added
  // from every thread that glances.
  mutable std::atomic<std::int64_t> featureNanoseconds_{0}, classifyNanoseconds_{0};
};

/// Whether the agent may saccade this tick given what it remembers: always when its
/// perception's `saccade_interval` is 0 (under half a tick), else only when no percept in
/// `memory` was classified within the interval (rounded to whole ticks). A look whose answer
/// was unknown leaves no percept, so the agent may look again on the next tick.
SOMOD_RUNTIME_EXPORT bool saccadeAllowed(const Model& model, const State& state, int agent,
                                         const std::vector<Percept>& memory);

/// Why a model cannot serve an agent: its retina differs from the agent's, or it knows none
/// of the world's classes. Errors name the world file and the agent's perception pointer.
SOMOD_RUNTIME_EXPORT formats::Diagnostics checkPerceptionModel(const Model& model, int agent,
                                                               const PerceptionModel& classifier,
                                                               const std::string& modelFile);

/// Where an agent's trained model is: its perception.model relative to the world file, else
/// the default model shipped in resourceDir()/models for its retina ("default-1d.yml",
/// "default-2d.yml").
SOMOD_RUNTIME_EXPORT std::string perceptionModelFile(const Model& model, int agent);

/// One perceiver per agent, each agent's own (oracle or retina; agents sharing a model file
/// share one retina perceiver).
class SOMOD_RUNTIME_EXPORT AgentPerceivers : public Perceiver {
 public:
  std::string name() const override;
  void perceive(const Model& model, const State& state, int agent, Rng& rng,
                std::vector<Percept>& out) override;
  /// The perceiver of one agent.
  Perceiver& of(int agent) const { return *perAgent_[static_cast<std::size_t>(agent)]; }
  bool costly() const override;
  StageSeconds takeStageSeconds() override;
  Wish prepare(const Model& model, const State& state, int agent, Rng rng) override;
  void finish(const Model& model, const State& state, int agent, Rng& rng, bool granted,
              std::vector<Percept>& out) override;

 private:
  friend SOMOD_RUNTIME_EXPORT std::unique_ptr<AgentPerceivers> makePerceivers(
      const Model&, const std::string&, formats::Diagnostics&);
  std::vector<std::unique_ptr<Perceiver>> owned_;
  std::vector<Perceiver*> perAgent_;
};

/// The perceivers of a world's agents: each agent's perception.perceiver, or `override`
/// ("oracle" or "retina") for all when not empty. Retina agents' models are loaded and
/// checked; null with the reasons in `out` when one cannot be used.
SOMOD_RUNTIME_EXPORT std::unique_ptr<AgentPerceivers> makePerceivers(const Model& model,
                                                                     const std::string& override,
                                                                     formats::Diagnostics& out);

}  // namespace somod::runtime
