// The retina perceiver: what agents know of the world comes from their simulated eyes. Each
// tick an agent looks once: its near objects are ray-traced into both retinas, candidate
// regions found, one attended (the one it knows least about), classified by the trained
// model, localised by stereo, and mapped to a smart object instance. What it saw recently
// stays in its percepts for a while (a short visual memory).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>

#include "percept_memory.h"
#include "somod/runtime/perceivers.h"
#include "specks.h"

namespace somod::runtime {

namespace {

constexpr double kPartMargin = 0.05;   // metres around an instance's bounds for parts
constexpr double kNarrowShare = 0.25;  // of an instance's widest extent: narrower is a part

}  // namespace

bool saccadeAllowed(const Model& model, const State& state, int agent,
                    const std::vector<Percept>& memory) {
  const double interval = model.agents[static_cast<std::size_t>(agent)].perception.saccadeInterval;
  const double slack = 0.5 * model.timeStep;  // whole ticks: 0.08 s at 0.02 s is 4 of them
  if (interval < slack) return true;
  return std::none_of(memory.begin(), memory.end(), [&](const Percept& p) {
    return p.classIndex >= 0 && state.time - p.classifiedAt < interval - slack;
  });
}

struct RetinaPerceiver::View {
  EyePoses eyes;
  std::shared_ptr<const RetinaRenderer::Scene> scene;
};

struct RetinaPerceiver::Prepared {
  std::int64_t tick = -1;
  std::vector<Percept> memory;
  Glance glance;  // the overview, nothing attended
  View view;
  Rng rng{0};  // where the overview left the agent's stream: a granted saccade goes on from it
};

struct RetinaPerceiver::SceneSlot {
  std::mutex mutex;
  std::vector<int> instances;
  std::vector<Iso3> poses;  // every part of those instances, in turn
  std::shared_ptr<const RetinaRenderer::Scene> scene;
  // prepare()'s look without a saccade and the memory it had, for finish() when none is
  // granted.
  std::optional<Prepared> prepared;
  Look spare;  // the buffers of the agent's last look (takeLook(), keepLook())
  // The narrow regions of the agent's overview this tick and of its kTicksBack before.
  detail::NarrowRegions narrowNow;
  std::vector<detail::NarrowRegions> narrowBefore;  // the latest last
};

RetinaPerceiver::RetinaPerceiver(const Model& model,
                                 std::shared_ptr<const PerceptionModel> classifier)
    : renderer_(model), classifier_(std::move(classifier)) {
  for (const std::string& name : classifier_->classes())
    classMap_.push_back(model.classIndex(name));
  for (std::size_t a = 0; a < model.agents.size(); ++a)
    scenes_.push_back(std::make_unique<SceneSlot>());
}

RetinaPerceiver::~RetinaPerceiver() = default;

std::shared_ptr<const RetinaRenderer::Scene> RetinaPerceiver::sceneFor(
    const State& state, int agent, const std::vector<int>& instances) const {
  if (agent < 0 || agent >= static_cast<int>(scenes_.size()))
    return renderer_.scene(state, instances);
  SceneSlot& slot = *scenes_[static_cast<std::size_t>(agent)];
  const std::lock_guard<std::mutex> lock(slot.mutex);
  // Compared in place: most ticks nothing moved, and they allocate nothing.
  bool same = slot.scene && slot.instances == instances;
  std::size_t k = 0;
  for (std::size_t n = 0; same && n < instances.size(); ++n)
    for (const Iso3& pose : state.instances[static_cast<std::size_t>(instances[n])].partWorld) {
      if (k >= slot.poses.size() || pose.matrix() != slot.poses[k].matrix()) {
        same = false;
        break;
      }
      ++k;
    }
  if (same && k == slot.poses.size()) return slot.scene;
  slot.scene = renderer_.scene(state, instances);
  slot.instances = instances;
  slot.poses.clear();
  for (int i : instances) {
    const std::vector<Iso3>& parts = state.instances[static_cast<std::size_t>(i)].partWorld;
    slot.poses.insert(slot.poses.end(), parts.begin(), parts.end());
  }
  return slot.scene;
}

Look RetinaPerceiver::takeLook(int agent) const {
  if (agent < 0 || agent >= static_cast<int>(scenes_.size())) return Look{};
  SceneSlot& slot = *scenes_[static_cast<std::size_t>(agent)];
  const std::lock_guard<std::mutex> lock(slot.mutex);
  Look look = std::move(slot.spare);
  slot.spare = Look{};  // a moved-from look keeps its images' sizes, not their pixels
  return look;
}

void RetinaPerceiver::keepLook(int agent, Look&& look) const {
  if (agent < 0 || agent >= static_cast<int>(scenes_.size())) return;
  SceneSlot& slot = *scenes_[static_cast<std::size_t>(agent)];
  const std::lock_guard<std::mutex> lock(slot.mutex);
  slot.spare = std::move(look);
}

RetinaPerceiver::View RetinaPerceiver::viewOf(const Model& model, const State& state,
                                              int agent) const {
  std::vector<int> instances;
  for (const auto& [instance, distance] : state.agents[static_cast<std::size_t>(agent)].near) {
    (void)distance;
    instances.push_back(instance);
  }
  return View{eyePoses(model, state, agent), sceneFor(state, agent, instances)};
}

std::vector<char> RetinaPerceiver::unconfirmedSpecks(const Model& model, const State& state,
                                                     int agent, const EyePoses& eyes,
                                                     const Look& look) const {
  const PipelineSettings& pipeline = classifier_->pipeline();
  if (agent < 0 || agent >= static_cast<int>(scenes_.size()) || pipeline.retina.height != 1)
    return {};
  detail::NarrowRegions now = detail::narrowRegions(look, eyes, pipeline.retina, state.tick);
  SceneSlot& slot = *scenes_[static_cast<std::size_t>(agent)];
  const std::lock_guard<std::mutex> lock(slot.mutex);
  // Another glance on the same tick (a query's, perception_measures' count) is checked
  // against the same overviews before.
  if (slot.narrowNow.tick != state.tick) {
    if (slot.narrowBefore.size() >= static_cast<std::size_t>(detail::kTicksBack))
      slot.narrowBefore.erase(slot.narrowBefore.begin());
    slot.narrowBefore.push_back(std::move(slot.narrowNow));
  }
  slot.narrowNow = std::move(now);
  return detail::unconfirmedSpecks(look, eyes, slot.narrowBefore, state.tick, pipeline,
                                   model.agents[static_cast<std::size_t>(agent)].perception.noise);
}

int RetinaPerceiver::leastKnown(const Model& model, const State& state, int agent, const Vec3& eye,
                                const std::vector<Percept>& memory,
                                const std::vector<Region>& regions,
                                const std::vector<char>& skip) const {
  const formats::PerceptionSettings& settings =
      model.agents[static_cast<std::size_t>(agent)].perception;
  // Unknown first (no percept, or one whose evidence is not yet enough), else the one
  // classified longest ago; the nearer the centre on a tie.
  const double focal = classifier_->pipeline().retina.focal();
  const bool strip = classifier_->pipeline().retina.height == 1;
  int best = -1;
  double bestScore = -1e18;
  for (std::size_t i = 0; i < regions.size(); ++i) {
    if (i < skip.size() && skip[i] != 0) continue;  // a speck seen once
    double age = 1e6;                               // unknown
    const memory::Measurement m = memory::ofRegion(regions[i], eye, focal, strip);
    for (const Percept& p : memory)  // one still unknown is looked at again
      if (p.classIndex >= 0 && memory::near(p, m)) age = std::min(age, state.time - p.classifiedAt);
    const double centre = std::abs(0.5 * (regions[i].x0 + regions[i].x1) - 0.5 * settings.width);
    const double score = std::min(age, 100.0) - 0.01 * centre;
    if (score > bestScore) {
      bestScore = score;
      best = static_cast<int>(i);
    }
  }
  return best >= 0 && bestScore < settings.refresh ? -1 : best;  // -1: everything is fresh
}

void RetinaPerceiver::attendRegion(const Model& model, const State& state, int agent,
                                   const View& view, Rng& rng, int focus,
                                   const std::vector<Percept>& memory, Glance& g) const {
  const AgentState& a = state.agents[static_cast<std::size_t>(agent)];
  const formats::PerceptionSettings& settings =
      model.agents[static_cast<std::size_t>(agent)].perception;
  runtime::attend(g.look, focus, renderer_, *view.scene, view.eyes, classifier_->pipeline(),
                  settings.range, settings.noise, rng);
  if (!g.look.observation) return;
  const Observation& obs = *g.look.observation;
  const auto start = std::chrono::steady_clock::now();
  g.prediction = classifier_->predict(obs.features, settings.confidence);
  classifyNanoseconds_ +=
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start)
          .count();
  featureNanoseconds_ += static_cast<std::int64_t>(1e9 * obs.featureSeconds);
  Percept p;
  p.classIndex =
      g.prediction.label >= 0 ? classMap_[static_cast<std::size_t>(g.prediction.label)] : -1;
  p.confidence = g.prediction.confidence;
  p.position = obs.region.position;
  p.error = obs.region.error;
  p.distance = obs.region.depth;
  p.whole = !(obs.region.besideObject || obs.fovea.attachedAbove || obs.fovea.pieceOfLarger);
  p.seenAt = p.classifiedAt = state.time;
  // A whole object's place from both eyes' foveal views, where they matched: stereo on the
  // silhouette's hundreds of pixels, not on the strips' few, with the foveal views' error. A
  // part (or an inset, whatever its mask) keeps the strips' place, its own: the foveal views
  // frame the shape around it.
  const bool foveal = obs.fovea.stereoDepth && p.whole && !obs.region.inset && !obs.fovea.inset;
  if (foveal) {
    p.position = obs.fovea.stereoPosition;
    p.distance = obs.fovea.depth;
  }
  const double focal = classifier_->pipeline().retina.focal();
  const bool strip = classifier_->pipeline().retina.height == 1;
  const memory::Measurement place =
      foveal ? memory::measured(view.eyes.left, p.position, obs.fovea.stereoError,
                                0.5 * obs.fovea.metresPerColumn, 0.5 * obs.fovea.metresPerRow)
             : memory::ofRegion(obs.region, view.eyes.left, focal, strip);
  // The class is what this look and the earlier ones of the percept its place matches say
  // together: one doubtful look neither forgets nor overturns what several agreed on.
  p.evidence = memory::lookEvidence(g.prediction, classMap_, model.classes.size());
  g.prior = memory::matching(memory, place);
  memory::fuseEvidence(p, g.prior >= 0 ? &memory[static_cast<std::size_t>(g.prior)] : nullptr,
                       settings.confidence);
  const double width = (obs.region.x1 - obs.region.x0) * obs.region.depth / focal;
  // The instance is looked for within three of the strips' errors of the place (p.error is
  // still the region's: half a pixel of disparity), then the percept takes its measurement's.
  associate(model, state, a, p, obs.fovea.pieceOfLarger || obs.region.inset, width);
  p.covariance = place.covariance;
  p.error = memory::largestDeviation(place.covariance);
  g.percept = p;
  g.fovealPlace = foveal;
}

RetinaPerceiver::Glance RetinaPerceiver::glance(const Model& model, const State& state, int agent,
                                                Rng& rng, const std::vector<Percept>& memory,
                                                bool saccade) const {
  return glance(model, state, agent, viewOf(model, state, agent), rng, memory, saccade);
}

RetinaPerceiver::Glance RetinaPerceiver::glance(const Model& model, const State& state, int agent,
                                                const View& view, Rng& rng,
                                                const std::vector<Percept>& memory,
                                                bool saccade) const {
  const formats::PerceptionSettings& settings =
      model.agents[static_cast<std::size_t>(agent)].perception;
  Glance g;
  g.look = takeLook(agent);
  runtime::overview(renderer_, *view.scene, view.eyes, classifier_->pipeline(), settings.range,
                    settings.noise, rng, g.look);
  g.passedOver = unconfirmedSpecks(model, state, agent, view.eyes, g.look);
  const int focus =
      leastKnown(model, state, agent, view.eyes.left, memory, g.look.regions, g.passedOver);
  if (saccade)
    attendRegion(model, state, agent, view, rng, focus, memory, g);
  else
    g.wanted = focus;  // too soon after the last, or not granted one (perception.md, "Pacing")
  return g;
}

Perceiver::StageSeconds RetinaPerceiver::takeStageSeconds() {
  StageSeconds s;
  s.features = 1e-9 * static_cast<double>(featureNanoseconds_.exchange(0));
  s.classify = 1e-9 * static_cast<double>(classifyNanoseconds_.exchange(0));
  return s;
}

std::vector<Percept> RetinaPerceiver::remembered(const Model& model, const State& state,
                                                 int agent) {
  const double memory = model.agents[static_cast<std::size_t>(agent)].perception.memory;
  std::vector<Percept> out;
  for (const Percept& p : state.agents[static_cast<std::size_t>(agent)].percepts)
    if (state.time - p.seenAt < memory) out.push_back(p);
  return out;
}

void RetinaPerceiver::perceive(const Model& model, const State& state, int agent, Rng& rng,
                               std::vector<Percept>& out) {
  out = remembered(model, state, agent);
  const View view = viewOf(model, state, agent);
  Glance g = glance(model, state, agent, view, rng, out, saccadeAllowed(model, state, agent, out));
  remember(state, view.eyes.left, g, out);
  keepLook(agent, std::move(g.look));
}

Perceiver::Wish RetinaPerceiver::prepare(const Model& model, const State& state, int agent,
                                         Rng rng) {
  std::vector<Percept> memory = remembered(model, state, agent);
  View view = viewOf(model, state, agent);
  Glance g = glance(model, state, agent, view, rng, memory, false);
  Wish w;
  w.saccade = g.wanted >= 0 && saccadeAllowed(model, state, agent, memory);
  for (const Percept& p : memory) w.lastClassified = std::max(w.lastClassified, p.classifiedAt);
  if (agent >= 0 && agent < static_cast<int>(scenes_.size())) {
    SceneSlot& slot = *scenes_[static_cast<std::size_t>(agent)];
    const std::lock_guard<std::mutex> lock(slot.mutex);
    slot.prepared = Prepared{state.tick, std::move(memory), std::move(g), std::move(view), rng};
  }
  return w;
}

void RetinaPerceiver::finish(const Model& model, const State& state, int agent, Rng& rng,
                             bool granted, std::vector<Percept>& out) {
  std::optional<Prepared> prepared;
  if (agent >= 0 && agent < static_cast<int>(scenes_.size())) {
    SceneSlot& slot = *scenes_[static_cast<std::size_t>(agent)];
    const std::lock_guard<std::mutex> lock(slot.mutex);
    prepared.swap(slot.prepared);
  }
  // Never prepared (or for another tick): the look is made as with no budget.
  if (!prepared || prepared->tick != state.tick) {
    perceive(model, state, agent, rng, out);
    return;
  }
  // Granted, the saccade perceive() would make goes on from the prepared overview with the
  // stream where that overview left it: the same look, the overview rendered once.
  Glance& g = prepared->glance;
  if (granted) {
    rng = prepared->rng;
    attendRegion(model, state, agent, prepared->view, rng, g.wanted, prepared->memory, g);
    g.wanted = -1;
  }
  out = std::move(prepared->memory);
  remember(state, prepared->view.eyes.left, g, out);
  keepLook(agent, std::move(g.look));
}

void RetinaPerceiver::remember(const State& state, const Vec3& eye, const Glance& g,
                               std::vector<Percept>& out) const {
  const RetinaSpec& retina = classifier_->pipeline().retina;
  memory::remember(g.look, g.percept, g.prior, g.fovealPlace, eye, retina.focal(),
                   retina.height == 1, state.time, out);
}

void RetinaPerceiver::associate(const Model& model, const State& state, const AgentState& a,
                                Percept& p, bool piece, double width) const {
  // The class index fetches the smart object: the instance of that class where the eyes put
  // the object (a whole object) — even when it looked attached, the class is the better
  // evidence (a primitive standing on a counter) — or else, for a part, the instance whose
  // bounds hold it and the part of it nearest. A piece of an object of one part is that
  // object. A region much narrower than an instance of several parts is a part of it (a
  // chair's leg across the strip, its seat out of view), whatever the class says.
  const auto severalParts = [&](int instance) { return model.objectOf(instance).parts.size() > 1; };
  const auto narrow = [&](int instance) {
    return width < kNarrowShare * state.instances[static_cast<std::size_t>(instance)]
                                      .bounds.size()
                                      .head<2>()
                                      .maxCoeff();
  };
  // The part of an instance nearest the percept, if nearer than `best` (which it lowers).
  const auto nearestPart = [&](int instance, double& best) {
    const InstanceState& is = state.instances[static_cast<std::size_t>(instance)];
    const ObjectModel& om = model.objectOf(instance);
    int nearest = -1;
    for (std::size_t part = 0; part < om.parts.size(); ++part) {
      const double d =
          (om.parts[part].bounds.transformed(is.partWorld[part]).center() - p.position).norm();
      if (d < best) {
        best = d;
        nearest = static_cast<int>(part);
      }
    }
    return nearest;
  };
  double best = 1e18;
  for (const auto& [instance, distance] : a.near) {
    (void)distance;
    if (model.objectOf(instance).classIndex != p.classIndex) continue;
    const InstanceState& is = state.instances[static_cast<std::size_t>(instance)];
    const double d = (is.bounds.center() - p.position).norm();
    const double limit = std::max(0.3, 3.0 * p.error) + 0.5 * is.bounds.size().head<2>().norm();
    if (d < limit && d < best) {
      best = d;
      p.instance = instance;
      p.whole = !severalParts(instance) || !(piece || narrow(instance));
    }
  }
  if (p.instance >= 0) {
    // A piece of the instance the class fetched: the part of it nearest the piece.
    best = 1e18;
    if (!p.whole) p.part = nearestPart(p.instance, best);
    return;
  }
  for (const auto& [instance, distance] : a.near) {
    (void)distance;
    const InstanceState& is = state.instances[static_cast<std::size_t>(instance)];
    // Within the margin, or within the position's own error (stereo on a few pixels).
    const double margin = std::max(kPartMargin, 2.0 * p.error);
    Aabb inflated = is.bounds;
    inflated.add(is.bounds.min - Vec3::Constant(margin));
    inflated.add(is.bounds.max + Vec3::Constant(margin));
    if ((p.position.array() < inflated.min.array()).any() ||
        (p.position.array() > inflated.max.array()).any())
      continue;
    if (const int part = nearestPart(instance, best); part >= 0) {
      p.instance = instance;
      p.part = part;
    }
  }
  if (p.instance >= 0 && severalParts(p.instance) && narrow(p.instance)) p.whole = false;
}

}  // namespace somod::runtime
