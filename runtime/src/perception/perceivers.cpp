// Choosing each agent's perceiver, and checking that a trained model fits the agent.
#include "somod/runtime/perceivers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "somod/runtime/compile.h"

namespace somod::runtime {

namespace fs = std::filesystem;

namespace {

formats::Diagnostic agentError(const Model& model, int agent, const std::string& field,
                               std::string code, std::string message, std::string suggestion = {}) {
  formats::Diagnostic d;
  d.code = std::move(code);
  d.file = model.file;
  d.pointer =
      "/agents/" + std::to_string(agent) + "/perception" + (field.empty() ? "" : "/" + field);
  d.message = std::move(message);
  d.suggestion = std::move(suggestion);
  return d;
}

std::string describeRetina(const formats::PerceptionSettings& s) {
  char text[96];
  std::snprintf(text, sizeof text, "%s %d x %d px, %.3f rad", s.retina.c_str(), s.width,
                s.retina == "1d" ? 1 : s.height, s.fieldOfView);
  return text;
}

}  // namespace

formats::Diagnostics checkPerceptionModel(const Model& model, int agent,
                                          const PerceptionModel& classifier,
                                          const std::string& modelFile) {
  formats::Diagnostics out;
  const formats::PerceptionSettings& s = model.agents[static_cast<std::size_t>(agent)].perception;
  const RetinaSpec& r = classifier.pipeline().retina;
  const int height = s.retina == "1d" ? 1 : s.height;
  if (r.width != s.width || r.height != height || std::abs(r.fieldOfView - s.fieldOfView) > 1e-6)
    out.add(agentError(
        model, agent, "retina", "model-retina-mismatch",
        "agent '" + model.agents[static_cast<std::size_t>(agent)].name + "' has a " +
            describeRetina(s) + " retina but the model " + modelFile + " was trained for " +
            classifier.pipeline().describe(),
        "train a model for this retina with 'somod train' and name it in perception.model"));
  int known = 0;
  for (const std::string& c : classifier.classes()) known += model.classIndex(c) >= 0 ? 1 : 0;
  bool perceptible = false;
  for (const ObjectModel& om : model.objects) perceptible |= om.perceptible;
  if (known == 0 && perceptible)
    out.add(agentError(model, agent, "model", "model-classes-unknown",
                       "the model " + modelFile + " knows none of the world's classes",
                       "train it on this world's objects with 'somod train'"));
  return out;
}

std::string perceptionModelFile(const Model& model, int agent) {
  const formats::PerceptionSettings& s = model.agents[static_cast<std::size_t>(agent)].perception;
  if (!s.model.empty()) {
    const fs::path p(s.model);
    return p.is_absolute() ? p.string()
                           : (fs::path(model.file).parent_path() / p).lexically_normal().string();
  }
  return (fs::path(resourceDir()) / "models" / ("default-" + s.retina + ".yml")).string();
}

std::string AgentPerceivers::name() const {
  std::string result;
  for (const auto& p : owned_) {
    if (!result.empty()) result += "+";
    result += p->name();
  }
  return result.empty() ? "none" : result;
}

bool AgentPerceivers::costly() const {
  return std::any_of(owned_.begin(), owned_.end(), [](const auto& p) { return p->costly(); });
}

Perceiver::StageSeconds AgentPerceivers::takeStageSeconds() {
  StageSeconds sum;
  for (const auto& p : owned_) {
    const StageSeconds s = p->takeStageSeconds();
    sum.features += s.features;
    sum.classify += s.classify;
  }
  return sum;
}

void AgentPerceivers::perceive(const Model& model, const State& state, int agent, Rng& rng,
                               std::vector<Percept>& out) {
  perAgent_[static_cast<std::size_t>(agent)]->perceive(model, state, agent, rng, out);
}

Perceiver::Wish AgentPerceivers::prepare(const Model& model, const State& state, int agent,
                                         Rng rng) {
  return perAgent_[static_cast<std::size_t>(agent)]->prepare(model, state, agent, rng);
}

void AgentPerceivers::finish(const Model& model, const State& state, int agent, Rng& rng,
                             bool granted, std::vector<Percept>& out) {
  perAgent_[static_cast<std::size_t>(agent)]->finish(model, state, agent, rng, granted, out);
}

std::unique_ptr<AgentPerceivers> makePerceivers(const Model& model, const std::string& override,
                                                formats::Diagnostics& out) {
  auto result = std::unique_ptr<AgentPerceivers>(new AgentPerceivers);
  Perceiver* oracle = nullptr;
  std::map<std::string, Perceiver*> retinas;  // by model file
  bool ok = true;
  for (std::size_t i = 0; i < model.agents.size(); ++i) {
    const int agent = static_cast<int>(i);
    const std::string kind = override.empty() ? model.agents[i].perception.perceiver : override;
    if (kind == "oracle") {
      if (oracle == nullptr) {
        result->owned_.push_back(std::make_unique<OraclePerceiver>());
        oracle = result->owned_.back().get();
      }
      result->perAgent_.push_back(oracle);
      continue;
    }
    if (kind != "retina") {
      out.add(agentError(model, agent, "perceiver", "unknown-perceiver",
                         "unknown perceiver '" + kind + "'", "use \"retina\" or \"oracle\""));
      ok = false;
      continue;
    }
    const std::string file = perceptionModelFile(model, agent);
    auto found = retinas.find(file);
    if (found == retinas.end()) {
      formats::Diagnostics loading;
      std::shared_ptr<const PerceptionModel> classifier = PerceptionModel::load(file, loading);
      out.append(loading);
      if (!classifier) {
        ok = false;
        result->perAgent_.push_back(nullptr);
        continue;
      }
      result->owned_.push_back(std::make_unique<RetinaPerceiver>(model, classifier));
      found = retinas.emplace(file, result->owned_.back().get()).first;
    }
    const auto& retina = static_cast<const RetinaPerceiver&>(*found->second);
    const formats::Diagnostics fit = checkPerceptionModel(model, agent, retina.classifier(), file);
    out.append(fit);
    ok &= !fit.hasErrors();
    result->perAgent_.push_back(found->second);
  }
  if (!ok) return nullptr;
  return result;
}

}  // namespace somod::runtime
