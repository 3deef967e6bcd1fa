// A world definition to its compiled model: objects loaded once per file, instances with
// their variable overrides, agents with bodies and missions.
#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "compile_internal.h"
#include "somod/formats/io.h"
#include "somod/formats/suggest.h"

namespace somod::runtime {

namespace fs = std::filesystem;

namespace detail {

void WorldReporter::add(formats::Severity severity, const std::string& pointer, std::string code,
                        std::string message, std::string suggestion) {
  formats::Diagnostic d;
  d.severity = severity;
  d.code = std::move(code);
  d.file = world_.source.path;
  d.pointer = pointer;
  d.message = std::move(message);
  d.suggestion = std::move(suggestion);
  if (world_.source.text) {
    const formats::TextPosition p = world_.source.text->index().value(pointer);
    d.line = p.line;
    d.column = p.column;
  }
  out_.add(std::move(d));
}

void WorldReporter::error(const std::string& pointer, std::string code, std::string message,
                          std::string suggestion) {
  add(formats::Severity::Error, pointer, std::move(code), std::move(message),
      std::move(suggestion));
}

void WorldReporter::warning(const std::string& pointer, std::string code, std::string message,
                            std::string suggestion) {
  add(formats::Severity::Warning, pointer, std::move(code), std::move(message),
      std::move(suggestion));
}

void WorldReporter::locate(formats::Diagnostics& diagnostics) const {
  formats::Diagnostics fixed;
  for (formats::Diagnostic d : diagnostics.items()) {
    if (d.line == 0 && d.file == world_.source.path && world_.source.text && !d.pointer.empty()) {
      const formats::TextPosition p = world_.source.text->index().value(d.pointer);
      d.line = p.line;
      d.column = p.column;
    }
    fixed.add(std::move(d));
  }
  diagnostics = std::move(fixed);
}

}  // namespace detail

namespace {

bool fits(const formats::Variable& var, const Value& v) {
  using formats::VarType;
  switch (var.type) {
    case VarType::Bool:
      return std::holds_alternative<bool>(v);
    case VarType::Int:
      return std::holds_alternative<std::int64_t>(v);
    case VarType::Float:
      return std::holds_alternative<double>(v) || std::holds_alternative<std::int64_t>(v);
    case VarType::String:
      return std::holds_alternative<std::string>(v);
    case VarType::Enum:
      return std::holds_alternative<std::string>(v) &&
             std::find(var.values.begin(), var.values.end(), std::get<std::string>(v)) !=
                 var.values.end();
  }
  return false;
}

void checkPerception(const formats::PerceptionSettings& p, const std::string& ptr,
                     detail::WorldReporter& r) {
  if (p.perceiver != "retina" && p.perceiver != "oracle")
    r.error(ptr + "/perceiver", "bad-enum",
            "'perceiver' is \"retina\" or \"oracle\", not \"" + p.perceiver + "\"",
            formats::didYouMean(p.perceiver, {"retina", "oracle"}));
  if (p.retina != "1d" && p.retina != "2d")
    r.error(ptr + "/retina", "bad-enum", "'retina' is \"1d\" or \"2d\", not \"" + p.retina + "\"");
  if (p.width < 4 || p.width > 4096)
    r.error(ptr + "/width", "out-of-range", "'width' must be 4 to 4096 pixels");
  if (p.height < 1 || p.height > 4096)
    r.error(ptr + "/height", "out-of-range", "'height' must be 1 to 4096 pixels");
  if (!(p.fieldOfView > 0.0 && p.fieldOfView < M_PI))
    r.error(ptr + "/field_of_view", "out-of-range", "'field_of_view' must be in (0, pi) radians");
  if (!(p.noise >= 0.0)) r.error(ptr + "/noise", "out-of-range", "'noise' must be >= 0");
  if (!(p.range > 0.0)) r.error(ptr + "/range", "out-of-range", "'range' must be > 0 m");
  if (!(p.confidence >= 0.0 && p.confidence <= 1.0))
    r.error(ptr + "/confidence", "out-of-range", "'confidence' must be in [0, 1]");
  if (!(p.odometryNoise >= 0.0))
    r.error(ptr + "/odometry_noise", "out-of-range", "'odometry_noise' must be >= 0");
  if (!(p.memory > 0.0 && p.memory <= 3600.0))
    r.error(ptr + "/memory", "out-of-range", "'memory' must be in (0, 3600] seconds");
  if (!(p.refresh > 0.0 && p.refresh <= 3600.0))
    r.error(ptr + "/refresh", "out-of-range", "'refresh' must be in (0, 3600] seconds");
  if (!(p.saccadeInterval >= 0.0 && p.saccadeInterval <= 60.0))
    r.error(ptr + "/saccade_interval", "out-of-range",
            "'saccade_interval' must be in [0, 60] seconds");
  if (p.memory > 0.0 && p.memory <= 3600.0 && p.refresh >= p.memory && p.refresh <= 3600.0) {
    std::ostringstream m;
    m << "'refresh' (" << p.refresh << " s) is not shorter than 'memory' (" << p.memory
      << " s): a percept is forgotten before it is classified again, so every region in view "
         "is looked at as new";
    r.warning(ptr + "/refresh", "refresh-after-memory", m.str(),
              "make 'refresh' shorter than 'memory'");
  }
}

template <typename T>
void checkUniqueNames(const std::vector<T>& items, const char* list, const char* kind,
                      detail::WorldReporter& r) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string ptr = std::string("/") + list + "/" + std::to_string(i) + "/name";
    if (!formats::isIdentifier(items[i].name)) {
      r.error(ptr, "bad-name",
              std::string(kind) + " name '" + items[i].name + "' must be an identifier");
    } else if (!seen.insert(items[i].name).second) {
      r.error(ptr, "duplicate-name",
              std::string("duplicate ") + kind + " name '" + items[i].name + "'");
    }
  }
}

}  // namespace

CompileResult compileWorld(const formats::WorldSpec& world, const CompileOptions& given) {
  CompileResult result;
  formats::Diagnostics& d = result.diagnostics;
  detail::WorldReporter report(world, d);
  CompileOptions options = given;
  if (options.resourceDir.empty()) options.resourceDir = resourceDir();
  if (options.postures == nullptr) options.postures = &defaultPostures(&d);
  const fs::path base =
      world.source.path.empty() ? fs::path(".") : fs::path(world.source.path).parent_path();

  auto model = std::make_shared<Model>();
  model->file = world.source.path;
  model->name = world.name;
  model->timeStep = world.timeStep;
  model->seed = world.seed;
  model->ambient = world.ambient;
  model->saccadesPerTick = world.saccadesPerTick;
  model->lights = world.lights;
  model->places = world.places;
  if (!(world.timeStep > 0.0 && world.timeStep <= 1.0))
    report.error("/time_step", "out-of-range", "'time_step' must be in (0, 1] seconds");
  if (!(world.ambient >= 0.0 && world.ambient <= 1.0))
    report.error("/ambient", "out-of-range", "'ambient' must be in [0, 1]");
  if (world.saccadesPerTick < 0 || world.saccadesPerTick > 1000000)
    report.error("/saccades_per_tick", "out-of-range",
                 "'saccades_per_tick' must be 0 (no limit) to 1000000");
  for (std::size_t i = 0; i < world.lights.size(); ++i) {
    const std::string ptr = "/lights/" + std::to_string(i);
    const formats::Light& l = world.lights[i];
    if (!(l.color.minCoeff() >= 0.0 && l.color.maxCoeff() <= 1.0))
      report.error(ptr + "/color", "out-of-range", "light 'color' components must be in [0, 1]");
    if (!(l.intensity >= 0.0))
      report.error(ptr + "/intensity", "out-of-range", "light 'intensity' must be >= 0");
  }
  checkUniqueNames(world.objects, "objects", "object instance", report);
  checkUniqueNames(world.agents, "agents", "agent", report);
  checkUniqueNames(world.places, "places", "place", report);

  MeshCache meshes;
  std::map<std::string, int> objectByPath;
  std::vector<int> instanceObject(world.objects.size(), -1);
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    const formats::ObjectInstance& inst = world.objects[i];
    const std::string ptr = "/objects/" + std::to_string(i);
    const fs::path path = (base / inst.file).lexically_normal();
    const auto known = objectByPath.find(path.string());
    if (known != objectByPath.end()) {
      instanceObject[i] = known->second;
      continue;
    }
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      std::vector<std::string> nearby;
      for (const auto& entry :
           fs::directory_iterator(path.parent_path().empty() ? "." : path.parent_path(), ec))
        if (entry.path().extension() == ".smobj")
          nearby.push_back(entry.path().filename().string());
      const std::string close = formats::closestName(path.filename().string(), nearby);
      report.error(ptr + "/file", "missing-file",
                   "object file '" + inst.file + "' does not exist (looked for " +
                       fs::absolute(path).lexically_normal().string() + ")",
                   close.empty() ? ""
                                 : "did you mean '" +
                                       (fs::path(inst.file).parent_path() / close).string() + "'?");
      objectByPath[path.string()] = -1;
      continue;
    }
    formats::ObjectRead read = formats::readObjectFile(path.string());
    d.append(read.diagnostics);
    std::optional<ObjectModel> compiled;
    if (read.ok()) {
      compiled =
          compileObject(std::make_shared<const formats::SmartObject>(std::move(*read.object)),
                        options, meshes, d);
    }
    if (!compiled) {
      report.error(ptr + "/file", "bad-object",
                   "object file '" + inst.file + "' has errors (above)");
      objectByPath[path.string()] = -1;
      continue;
    }
    objectByPath[path.string()] = static_cast<int>(model->objects.size());
    instanceObject[i] = static_cast<int>(model->objects.size());
    model->objects.push_back(std::move(*compiled));
  }
  std::set<std::string> classes;
  for (const ObjectModel& o : model->objects) classes.insert(o.className);
  model->classes.assign(classes.begin(), classes.end());
  for (ObjectModel& o : model->objects) o.classIndex = model->classIndex(o.className);

  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    if (instanceObject[i] < 0) continue;
    const formats::ObjectInstance& inst = world.objects[i];
    const ObjectModel& object = model->objects[static_cast<std::size_t>(instanceObject[i])];
    InstanceModel im;
    im.name = inst.name;
    im.object = instanceObject[i];
    im.pose = inst.pose.isometry();
    for (const formats::Variable& v : object.variables) im.initialVariables.push_back(v.initial);
    for (const auto& [name, value] : inst.variables) {
      const std::string ptr =
          "/objects/" + std::to_string(i) + "/variables/" + formats::escapePointerToken(name);
      std::vector<std::string> names;
      for (const formats::Variable& v : object.variables) names.push_back(v.name);
      const auto it = std::find(names.begin(), names.end(), name);
      if (it == names.end()) {
        report.error(ptr, "unknown-reference",
                     "object '" + object.className + "' has no variable '" + name + "'",
                     formats::didYouMean(name, names));
        continue;
      }
      const formats::Variable& var = object.variables[static_cast<std::size_t>(it - names.begin())];
      if (!fits(var, value)) {
        report.error(ptr, "type-mismatch",
                     formats::valueToText(value) + " does not fit variable '" + name + "' (" +
                         formats::varTypeName(var.type) + ")");
        continue;
      }
      im.initialVariables[static_cast<std::size_t>(it - names.begin())] = value;
    }
    model->instances.push_back(std::move(im));
    model->bounds.add(object.restBounds.transformed(model->instances.back().pose));
  }

  const std::string bodies = (fs::path(options.resourceDir) / "bodies").string();
  for (std::size_t i = 0; i < world.agents.size(); ++i) {
    const formats::AgentSpec& a = world.agents[i];
    const std::string ptr = "/agents/" + std::to_string(i);
    AgentModel am;
    am.name = a.name;
    formats::Diagnostics bodyProblems;
    const formats::BodySpec spec =
        formats::resolveBody(a.body, bodies, world.source.path, ptr + "/body", bodyProblems);
    report.locate(bodyProblems);
    d.append(bodyProblems);
    am.body = compileBody(spec);
    am.start = Vec3(a.pose.translation.x(), a.pose.translation.y(), 0.0);
    am.startYaw = a.pose.rpy.z();
    am.perception = a.perception;
    checkPerception(a.perception, ptr + "/perception", report);
    if (!a.mission.empty()) {
      const fs::path path = (base / a.mission).lexically_normal();
      formats::MissionParse mission = formats::readMissionFile(path.string());
      d.append(mission.diagnostics);
      if (mission.ok()) {
        am.missionName = mission.mission.name;
        am.tasks =
            detail::compileMission(mission.mission, path.string(), *model, a.perception.range, d);
      } else {
        report.error(ptr + "/mission", "bad-mission",
                     "mission '" + a.mission + "' cannot be used (see above)");
      }
    }
    model->bounds.add(am.start);
    model->agents.push_back(std::move(am));
  }
  for (const formats::Place& p : world.places) model->bounds.add(p.position);
  if (!d.hasErrors()) detail::checkReachability(*model, report);
  if (!d.hasErrors()) result.model = std::move(model);
  return result;
}

CompileResult compileWorldFile(const std::string& path, const CompileOptions& options) {
  formats::WorldRead read = formats::readWorldFile(path);
  if (!read.ok()) {
    CompileResult result;
    result.diagnostics = std::move(read.diagnostics);
    return result;
  }
  CompileResult result = compileWorld(*read.world, options);
  formats::Diagnostics all = read.diagnostics;
  all.append(result.diagnostics);
  result.diagnostics = std::move(all);
  return result;
}

int Model::findInstance(const std::string& n) const {
  for (std::size_t i = 0; i < instances.size(); ++i)
    if (instances[i].name == n) return static_cast<int>(i);
  return -1;
}

int Model::findAgent(const std::string& n) const {
  for (std::size_t i = 0; i < agents.size(); ++i)
    if (agents[i].name == n) return static_cast<int>(i);
  return -1;
}

int Model::classIndex(const std::string& c) const {
  const auto it = std::lower_bound(classes.begin(), classes.end(), c);
  return it != classes.end() && *it == c ? static_cast<int>(it - classes.begin()) : -1;
}

}  // namespace somod::runtime
