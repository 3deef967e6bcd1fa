// Declared worlds: by file reference (compiled from the server's disk) or by definition
// (the world's JSON and the files it names, written to a private temporary folder, compiled,
// removed). Compiled worlds are shared by sessions; the four most recent stay cached.
#include "worlds.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "somod/runtime/compile.h"
#include "somod/runtime/perceivers.h"

namespace somod::runtime::service::detail {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kCachedWorlds = 4;

/// A temporary folder removed when it goes out of scope.
struct TempDir {
  fs::path path;
  TempDir() {
    std::random_device rd;
    std::ostringstream name;
    name << "somod-serve-" << std::hex << rd() << rd();
    path = fs::temp_directory_path() / name.str();
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

/// Writes a definition's files; the world goes deep enough that every "../" stays inside.
std::string writeDefinition(const Json& world, const TempDir& dir) {
  const Json& definition = world["definition"];
  if (!definition.is_object())
    throw ServiceError("bad-message", "'world/definition' must be an object");
  const Json files = world.value("files", Json::object());
  if (!files.is_object())
    throw ServiceError("bad-message", "'world/files' must map relative paths to contents");
  int depth = 0;
  for (const auto& [name, content] : files.items()) {
    const fs::path p(name);
    if (name.empty() || p.is_absolute())
      throw ServiceError("bad-message",
                         "'world/files' names must be relative paths: '" + name + "'");
    int ups = 0;
    for (const fs::path& piece : p) ups += piece == ".." ? 1 : 0;
    depth = std::max(depth, ups);
    if (!content.is_object() && !content.is_string())
      throw ServiceError("bad-message", "'world/files/" + name + "' must be JSON or a string");
  }
  if (depth > 8) throw ServiceError("bad-message", "'world/files' climbs more than 8 folders");
  fs::path worldDir = dir.path;
  for (int k = 0; k < depth; ++k) worldDir /= "w" + std::to_string(k);
  fs::create_directories(worldDir);
  for (const auto& [name, content] : files.items()) {
    const fs::path target = (worldDir / name).lexically_normal();
    const auto rel = target.lexically_relative(dir.path);
    if (rel.empty() || *rel.begin() == "..")
      throw ServiceError("bad-message", "'world/files' name leaves the world: '" + name + "'");
    fs::create_directories(target.parent_path());
    std::ofstream out(target, std::ios::binary);
    out << (content.is_string() ? content.get<std::string>() : content.dump(2));
  }
  const fs::path file = worldDir / "declared.world.json";
  std::ofstream(file, std::ios::binary) << definition.dump(2);
  return file.string();
}

}  // namespace

Json diagnosticsJson(const formats::Diagnostics& d) {
  Json out = Json::array();
  for (const formats::Diagnostic& x : d.items())
    out.push_back({{"severity", formats::severityName(x.severity)},
                   {"code", x.code},
                   {"file", x.file},
                   {"line", x.line},
                   {"column", x.column},
                   {"pointer", x.pointer},
                   {"message", x.message},
                   {"suggestion", x.suggestion}});
  return out;
}

WorldCache::WorldCache(std::shared_ptr<const PerceptionModel> serverModel,
                       std::string serverModelFile)
    : serverModel_(std::move(serverModel)), serverModelFile_(std::move(serverModelFile)) {}

std::shared_ptr<const DeclaredWorld> WorldCache::declare(const Json& world,
                                                         const std::string& perceiver,
                                                         Json* diagnostics) {
  if (!world.is_object() || (world.contains("file") == world.contains("definition")))
    throw ServiceError("bad-message", "'world' must hold either \"file\" or \"definition\"");
  if (!perceiver.empty() && perceiver != "oracle" && perceiver != "retina")
    throw ServiceError("bad-message", "'perceiver' must be \"oracle\" or \"retina\"");
  std::string key;
  std::string file;
  if (world.contains("file")) {
    if (!world["file"].is_string())
      throw ServiceError("bad-message", "'world/file' must be a path");
    file = world["file"].get<std::string>();
    std::error_code ec;
    const fs::path canonical = fs::canonical(file, ec);
    if (ec) throw ServiceError("declare-failed", file + ": cannot read the world: " + ec.message());
    const auto stamp = fs::last_write_time(canonical, ec).time_since_epoch().count();
    key = "file:" + canonical.string() + "@" + std::to_string(stamp);
  } else {
    key = "definition:" + std::to_string(std::hash<std::string>()(world.dump()));
  }
  key += "|" + perceiver;
  std::lock_guard<std::mutex> lock(mutex_);  // one compile at a time; others wait for it
  for (auto it = recent_.begin(); it != recent_.end(); ++it)
    if (it->first == key) {
      recent_.splice(recent_.begin(), recent_, it);
      return it->second;
    }
  std::shared_ptr<const DeclaredWorld> built;
  if (file.empty()) {
    const TempDir dir;
    built = build(writeDefinition(world, dir), perceiver, diagnostics);
  } else {
    built = build(file, perceiver, diagnostics);
  }
  recent_.emplace_front(key, built);
  if (recent_.size() > kCachedWorlds) recent_.pop_back();
  return built;
}

std::shared_ptr<const DeclaredWorld> WorldCache::build(const std::string& file,
                                                       const std::string& perceiver,
                                                       Json* diagnostics) {
  CompileResult compiled = compileWorldFile(file);
  if (!compiled.ok()) {
    if (diagnostics != nullptr) *diagnostics = diagnosticsJson(compiled.diagnostics);
    throw ServiceError("declare-failed", file + ": cannot compile the world (see diagnostics)");
  }
  auto out = std::make_shared<DeclaredWorld>();
  out->model = compiled.model;
  out->warnings = compiled.diagnostics;
  const Model& model = *out->model;
  formats::Diagnostics loading;
  std::shared_ptr<Perceiver> oracle = std::make_shared<OraclePerceiver>();
  std::shared_ptr<Perceiver> serverRetina;
  std::shared_ptr<AgentPerceivers> own;  // the agents' own choice, as somod run makes it
  for (std::size_t i = 0; i < model.agents.size(); ++i) {
    const int agent = static_cast<int>(i);
    const std::string kind = perceiver.empty() ? model.agents[i].perception.perceiver : perceiver;
    if (kind == "oracle") {
      out->perceivers.push_back(oracle);
      out->modelFiles.emplace_back();
    } else if (serverModel_ != nullptr) {
      if (!serverRetina) serverRetina = std::make_shared<RetinaPerceiver>(model, serverModel_);
      loading.append(checkPerceptionModel(model, agent, *serverModel_, serverModelFile_));
      out->perceivers.push_back(serverRetina);
      out->modelFiles.push_back(serverModelFile_);
    } else {
      if (!own) {
        own = std::shared_ptr<AgentPerceivers>(makePerceivers(model, perceiver, loading));
        if (!own) break;
      }
      // Aliasing: the agent's perceiver lives as long as the set that owns it.
      out->perceivers.push_back(std::shared_ptr<Perceiver>(own, &own->of(agent)));
      out->modelFiles.push_back(perceptionModelFile(model, agent));
    }
  }
  if (loading.hasErrors() || out->perceivers.size() != model.agents.size()) {
    if (diagnostics != nullptr) *diagnostics = diagnosticsJson(loading);
    throw ServiceError("declare-failed", file + ": the agents cannot perceive (see diagnostics)");
  }
  out->warnings.append(loading);
  return out;
}

}  // namespace somod::runtime::service::detail
