// Perception by the service: the run state an agent's look depends on goes out with each
// query (only what changed since the server last heard of it), the answer comes back as the
// agent's percepts.
#include <filesystem>

#include "somod/formats/io.h"
#include "somod/runtime/service/client.h"

namespace somod::runtime::service {

namespace {

bool samePercept(const Percept& a, const Percept& b) {
  return a.classIndex == b.classIndex && a.instance == b.instance && a.part == b.part &&
         a.whole == b.whole && a.position == b.position && a.error == b.error &&
         a.covariance == b.covariance && a.distance == b.distance && a.confidence == b.confidence &&
         a.seenAt == b.seenAt && a.classifiedAt == b.classifiedAt && a.evidence == b.evidence;
}

bool samePercepts(const std::vector<Percept>& a, const std::vector<Percept>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!samePercept(a[i], b[i])) return false;
  return true;
}

bool samePlaced(const std::vector<std::optional<Iso3>>& a,
                const std::vector<std::optional<Iso3>>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].has_value() != b[i].has_value()) return false;
    if (a[i] && a[i]->matrix() != b[i]->matrix()) return false;
  }
  return true;
}

}  // namespace

Json worldDefinition(const std::string& worldFile) {
  const formats::WorldRead read = formats::readWorldFile(worldFile);
  if (!read.world) throw ServiceError("declare-failed", worldFile + ": cannot read the world");
  const std::filesystem::path dir = std::filesystem::path(worldFile).parent_path();
  Json files = Json::object();
  auto add = [&](const std::string& name, bool json) {
    if (name.empty() || files.contains(name)) return;
    formats::Diagnostics d;
    const std::optional<std::string> text =
        formats::readTextFile((dir / name).string(), kDefaultMaxFrame, d);
    if (!text) throw ServiceError("declare-failed", (dir / name).string() + ": cannot read it");
    files[name] = json ? Json::parse(*text, nullptr, false) : Json(*text);
    if (files[name].is_discarded())
      throw ServiceError("declare-failed", (dir / name).string() + ": not JSON");
  };
  for (const formats::ObjectInstance& o : read.world->objects) add(o.file, true);
  for (const formats::AgentSpec& a : read.world->agents) add(a.mission, false);
  formats::Diagnostics d;
  const std::optional<std::string> text = formats::readTextFile(worldFile, kDefaultMaxFrame, d);
  return {{"definition", Json::parse(text.value_or("{}"), nullptr, false)}, {"files", files}};
}

RemotePerceiver::RemotePerceiver(std::unique_ptr<Client> client, const Model& model,
                                 const std::string& worldFile, const std::string& perceiver,
                                 bool byDefinition)
    : client_(std::move(client)) {
  const std::string path = std::filesystem::absolute(worldFile).lexically_normal().string();
  if (byDefinition) {
    const Json world = worldDefinition(path);
    declared_ = client_->declareDefinition(world["definition"], world["files"], perceiver);
  } else {
    declared_ = client_->declareFile(path, perceiver);
  }
  const Json& objects = declared_["objects"];
  const Json& agents = declared_["agents"];
  bool same = objects.is_array() && agents.is_array() && objects.size() == model.instances.size() &&
              agents.size() == model.agents.size();
  for (std::size_t i = 0; same && i < model.instances.size(); ++i)
    same = objects[i].value("name", "") == model.instances[i].name;
  if (!same)
    throw ServiceError("world-mismatch",
                       "the perception service declared a different world for " + path);
  // The server starts from the world's initial state, as makeState makes it.
  const State initial = makeState(model);
  for (std::size_t i = 0; i < model.instances.size(); ++i)
    sent_.push_back(
        {static_cast<int>(i), initial.instances[i].actions, initial.instances[i].placed});
  answered_.resize(model.agents.size());
}

RemotePerceiver::~RemotePerceiver() {
  if (client_) client_->goodbye();
}

std::string RemotePerceiver::failure() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return failure_;
}

void RemotePerceiver::perceive(const Model& model, const State& state, int agent, Rng& rng,
                               std::vector<Percept>& out) {
  (void)model;
  (void)rng;  // the server remakes it: Rng::stream(state.seed, state.tick, agent)
  std::lock_guard<std::mutex> lock(mutex_);
  out.clear();
  if (!failure_.empty()) return;
  const AgentState& a = state.agents[static_cast<std::size_t>(agent)];
  Query q;
  q.agent = agent;
  q.tick = state.tick;
  q.time = state.time;
  q.seed = state.seed;
  q.pose = {a.x, a.y, a.z, a.yaw, a.pan, a.tilt, a.vergence};
  q.near.emplace();
  for (const auto& [instance, distance] : a.near) {
    (void)distance;
    q.near->push_back(instance);
  }
  for (std::size_t i = 0; i < state.instances.size(); ++i) {
    const InstanceState& is = state.instances[i];
    InstanceUpdate& known = sent_[i];
    if (known.actions != is.actions || !samePlaced(known.placed, is.placed)) {
      known.actions = is.actions;
      known.placed = is.placed;
      q.instances.push_back(known);
    }
  }
  if (!samePercepts(a.percepts, answered_[static_cast<std::size_t>(agent)])) q.memory = a.percepts;
  try {
    Answer answer = client_->query(q);
    out = std::move(answer.percepts);
    answered_[static_cast<std::size_t>(agent)] = out;
  } catch (const ServiceError& e) {
    failure_ = e.what();
    out.clear();
  }
}

}  // namespace somod::runtime::service
