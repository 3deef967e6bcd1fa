// The protocol's session logic (docs/protocol.md): hello, declare, model, train, query,
// ping, goodbye; every bad request gets an error frame and the session goes on.
#include "session.h"

#include <algorithm>
#include <filesystem>

#include "somod/runtime/perceivers.h"
#include "somod/runtime/training.h"

namespace somod::runtime::service::detail {

namespace {

constexpr int kMaxDepth = 64;  // deeper JSON is refused before parsing (the parser recurses)

/// Nesting depth of a JSON text, counting brackets outside strings.
int nesting(const std::string& text) {
  int depth = 0, deepest = 0;
  bool inString = false, escaped = false;
  for (char c : text) {
    if (inString) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

bool sameToken(const std::string& a, const std::string& b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  for (std::size_t i = 0; i < a.size(); ++i)
    diff |= static_cast<unsigned char>(a[i] ^ (i < b.size() ? b[i] : 0));
  return diff == 0;
}

/// Text that is valid UTF-8: invalid bytes (a parser's message quoting the bad input)
/// become U+FFFD, so that every answer serialises.
std::string validUtf8(const std::string& text) {
  return Json::parse(Json(text).dump(-1, ' ', false, Json::error_handler_t::replace))
      .get<std::string>();
}

const std::vector<std::string> kCapabilities = {"retina-images", "train"};

}  // namespace

Reply Session::handle(const std::string& frame) {
  Reply reply;
  Json seq;
  try {
    if (nesting(frame) > kMaxDepth)
      throw ServiceError("bad-frame", "the frame nests deeper than 64 levels");
    Json request;
    try {
      request = Json::parse(frame);
    } catch (const Json::exception& e) {
      // parse_error, and out_of_range for a number too large for a double ("1e999"), found by
      // the protocol fuzzer: it used to be answered as an "internal" error.
      throw ServiceError("invalid-json", std::string("the frame is not JSON: ") + e.what());
    }
    if (!request.is_object()) throw ServiceError("bad-frame", "a frame must be a JSON object");
    if (request.contains("seq") && (request["seq"].is_number() || request["seq"].is_string()))
      seq = request["seq"];
    const auto type = request.find("type");
    if (type == request.end() || !type->is_string())
      throw ServiceError("bad-message", "'type' is missing or not a string");
    reply.type = type->get<std::string>();
    Json answer;
    if (reply.type == "hello") {
      answer = hello(request, reply);
    } else if (!greeted_) {
      throw ServiceError("hello-required", "send hello first (docs/protocol.md)");
    } else if (reply.type == "declare") {
      answer = declare(request);
    } else if (reply.type == "query") {
      answer = query(request);
    } else if (reply.type == "model") {
      answer = model(request);
    } else if (reply.type == "train") {
      answer = train(request);
    } else if (reply.type == "ping") {
      answer = {{"type", "pong"}};
    } else if (reply.type == "goodbye") {
      answer = {{"type", "goodbye"}};
      reply.close = true;
    } else {
      throw ServiceError("unknown-type", "unknown message type '" + reply.type +
                                             "' in protocol version " +
                                             std::to_string(kProtocolVersion));
    }
    if (!seq.is_null()) answer["seq"] = seq;
    reply.frames.push_back(std::move(answer));
  } catch (const ServiceError& e) {
    const bool fatal = e.code() == "unsupported-version" || e.code() == "unauthorized";
    Json error = errorJson(e.code(), validUtf8(e.what()), fatal, seq);
    if (e.code() == "declare-failed" || e.code() == "model-failed")
      error["diagnostics"] = lastDiagnostics_;
    reply.frames.push_back(std::move(error));
    reply.close = reply.close || fatal;
    reply.error = e.code() + ": " + e.what();
  } catch (const std::exception& e) {
    reply.frames.push_back(errorJson("internal", validUtf8(e.what()), false, seq));
    reply.error = std::string("internal: ") + e.what();
  }
  lastDiagnostics_ = Json::array();
  return reply;
}

Json Session::hello(const Json& request, Reply& reply) {
  (void)reply;
  const auto versions = request.find("versions");
  if (versions == request.end() || !versions->is_array())
    throw ServiceError("bad-message", "'versions' must list the protocol versions spoken");
  bool common = false;
  for (const Json& v : *versions)
    common |= v.is_number_integer() && v.get<int>() == kProtocolVersion;
  if (!common)
    throw ServiceError("unsupported-version",
                       "this server speaks protocol version " + std::to_string(kProtocolVersion));
  if (!context_.token.empty()) {
    const auto token = request.find("token");
    if (token == request.end() || !token->is_string() ||
        !sameToken(token->get<std::string>(), context_.token))
      throw ServiceError("unauthorized", "a valid token is required");
  }
  Json granted = Json::array();
  for (const Json& c : request.value("capabilities", Json::array()))
    if (c.is_string() && std::find(kCapabilities.begin(), kCapabilities.end(),
                                   c.get<std::string>()) != kCapabilities.end())
      granted.push_back(c);
  retinaImages_ = std::find(granted.begin(), granted.end(), Json("retina-images")) != granted.end();
  greeted_ = true;
  return {{"type", "hello"},
          {"version", kProtocolVersion},
          {"server", context_.serverName},
          {"capabilities", granted},
          {"limits", context_.limits}};
}

Json Session::declare(const Json& request) {
  const auto world = request.find("world");
  if (world == request.end()) throw ServiceError("bad-message", "'world' is missing");
  std::string perceiver;
  if (request.contains("perceiver")) {
    if (!request["perceiver"].is_string())
      throw ServiceError("bad-message", "'perceiver' must be \"oracle\" or \"retina\"");
    perceiver = request["perceiver"].get<std::string>();
  }
  if (request.contains("seed") && !request["seed"].is_number_unsigned())
    throw ServiceError("bad-message", "'seed' must be an unsigned integer");
  std::shared_ptr<const DeclaredWorld> declared =
      context_.worlds->declare(*world, perceiver, &lastDiagnostics_);
  perceivers_.clear();  // before the world they may refer to
  world_ = declared;
  perceivers_ = world_->perceivers;
  const Model& m = *world_->model;
  seed_ = request.value("seed", m.seed);
  state_ = makeState(m, seed_);
  Json objects = Json::array(), agents = Json::array();
  for (std::size_t i = 0; i < m.instances.size(); ++i) {
    const ObjectModel& om = m.objects[static_cast<std::size_t>(m.instances[i].object)];
    Json parts = Json::array();
    for (const PartModel& p : om.parts) parts.push_back(p.name);
    objects.push_back({{"id", i},
                       {"name", m.instances[i].name},
                       {"object", std::filesystem::path(om.file).stem().string()},
                       {"class", om.className},
                       {"perceptible", om.perceptible},
                       {"parts", parts},
                       {"actions", om.actions.size()}});
  }
  for (std::size_t i = 0; i < m.agents.size(); ++i)
    agents.push_back({{"id", i},
                      {"name", m.agents[i].name},
                      {"perceiver", perceivers_[i]->name()},
                      {"model", world_->modelFiles[i]},
                      {"field_of_view", m.agents[i].perception.fieldOfView},
                      {"range", m.agents[i].perception.range}});
  return {{"type", "declared"}, {"objects", objects},
          {"agents", agents},   {"classes", m.classes},
          {"seed", seed_},      {"warnings", diagnosticsJson(world_->warnings)}};
}

std::vector<int> Session::agentsOf(const Json& request) const {
  const int n = static_cast<int>(world_->model->agents.size());
  std::vector<int> agents;
  if (!request.contains("agents")) {
    for (int i = 0; i < n; ++i) agents.push_back(i);
    return agents;
  }
  if (!request["agents"].is_array()) throw ServiceError("bad-message", "'agents' must be an array");
  for (const Json& a : request["agents"]) {
    if (!a.is_number_integer() || a.get<std::int64_t>() < 0 || a.get<std::int64_t>() >= n)
      throw ServiceError("bad-agent", "no agent " + a.dump() + " in the declared world");
    agents.push_back(a.get<int>());
  }
  return agents;
}

Json Session::installModel(std::shared_ptr<const PerceptionModel> classifier,
                           const std::string& file, const std::vector<int>& agents) {
  const Model& m = *world_->model;
  formats::Diagnostics fit;
  for (int a : agents) fit.append(checkPerceptionModel(m, a, *classifier, file));
  if (fit.hasErrors()) {
    lastDiagnostics_ = diagnosticsJson(fit);
    throw ServiceError("model-failed", file + " does not fit the agents (see diagnostics)");
  }
  auto retina = std::make_shared<RetinaPerceiver>(m, classifier);
  for (int a : agents) perceivers_[static_cast<std::size_t>(a)] = retina;
  return {{"type", "model"},
          {"classes", classifier->classes()},
          {"retina", classifier->pipeline().describe()},
          {"agents", agents}};
}

Json Session::model(const Json& request) {
  if (!world_) throw ServiceError("not-declared", "model before declare: declare a world first");
  if (!request.contains("file") || !request["file"].is_string())
    throw ServiceError("bad-message", "'file' must name a model file");
  const std::vector<int> agents = agentsOf(request);
  const std::string file = request["file"].get<std::string>();
  formats::Diagnostics loading;
  std::shared_ptr<const PerceptionModel> classifier = PerceptionModel::load(file, loading);
  if (!classifier) {
    lastDiagnostics_ = diagnosticsJson(loading);
    throw ServiceError("model-failed", file + ": cannot load the model (see diagnostics)");
  }
  return installModel(classifier, file, agents);
}

Json Session::train(const Json& request) {
  if (!world_) throw ServiceError("not-declared", "train before declare: declare a world first");
  const std::vector<int> agents = agentsOf(request);
  if (agents.empty()) throw ServiceError("bad-message", "'agents' is empty");
  const Model& m = *world_->model;
  TrainingOptions t;
  t.classifier = request.value("classifier", std::string("mlp"));
  if (t.classifier != "mlp" && t.classifier != "som" && t.classifier != "knn")
    throw ServiceError("bad-message", "'classifier' must be mlp, som or knn");
  const Json views = request.value("views", Json(200));
  if (!views.is_number_integer() || views.get<int>() < 10 ||
      views.get<int>() > context_.maxTrainViews)
    throw ServiceError("bad-message", "'views' must be an integer from 10 to " +
                                          std::to_string(context_.maxTrainViews));
  t.views = views.get<int>();
  const Json seed = request.value("seed", Json(1));
  if (!seed.is_number_unsigned()) throw ServiceError("bad-message", "'seed' must be unsigned");
  t.seed = t.classifierOptions.seed = seed.get<std::uint64_t>();
  const formats::PerceptionSettings& s = m.agents[static_cast<std::size_t>(agents[0])].perception;
  t.pipeline.retina.width = s.width;
  t.pipeline.retina.height = s.retina == "1d" ? 1 : s.height;
  t.pipeline.retina.fieldOfView = s.fieldOfView;
  TrainingReport report;
  std::string error;
  std::shared_ptr<const PerceptionModel> classifier = trainPerception(m.objects, t, report, error);
  if (!classifier) throw ServiceError("model-failed", "cannot train: " + error);
  Json answer = installModel(classifier, "(trained)", agents);
  answer["accuracy"] = report.test.accuracy;
  return answer;
}

}  // namespace somod::runtime::service::detail
