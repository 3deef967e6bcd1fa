// Reader and canonical writer of .world.json files.
#include "behaviour_json.h"
#include "canonical_json.h"
#include "field_reader.h"
#include "json_text.h"
#include "somod/formats/io.h"
#include "writer_common.h"

namespace somod::formats {

namespace {

using detail::Fields;
using detail::OJson;
using detail::ReadContext;
using detail::toJson;

PerceptionSettings readPerception(const Json& json, const std::string& pointer, ReadContext& ctx) {
  PerceptionSettings p;
  Fields f(json, pointer, ctx,
           {"perceiver", "retina", "width", "height", "field_of_view", "noise", "range", "model",
            "confidence", "odometry_noise", "memory", "refresh", "saccade_interval"});
  p.perceiver = f.string("perceiver", p.perceiver);
  p.retina = f.string("retina", p.retina);
  p.width = f.integer("width", p.width);
  p.height = f.integer("height", p.retina == "2d" ? p.width : 1);
  p.fieldOfView = f.number("field_of_view", p.fieldOfView);
  p.noise = f.number("noise", p.noise);
  p.range = f.number("range", p.range);
  p.model = f.string("model");
  p.confidence = f.number("confidence", p.confidence);
  p.odometryNoise = f.number("odometry_noise", p.odometryNoise);
  p.memory = f.number("memory", p.memory);
  p.refresh = f.number("refresh", p.refresh);
  p.saccadeInterval = f.number("saccade_interval", p.saccadeInterval);
  p.extra = f.extra();
  return p;
}

}  // namespace

WorldRead readWorldText(std::string_view text, const std::string& path,
                        const ReadOptions& options) {
  WorldRead result;
  detail::ParsedJson parsed = detail::parseJsonText(text, path, options, result.diagnostics);
  if (!parsed.root) return result;
  ReadContext ctx(path, parsed.source.get(), result.diagnostics);
  const Json& root = *parsed.root;
  result.fileVersion = detail::checkHeader(root, kWorldFormatName, kWorldFormatVersion, ctx);
  if (result.fileVersion == 0) return result;
  WorldSpec w;
  w.source.path = path;
  w.source.text = parsed.source;
  Fields f(root, "", ctx,
           {"format", "version", "name", "time_step", "seed", "ambient", "saccades_per_tick",
            "lights", "places", "objects", "agents"});
  w.name = f.string("name");
  w.timeStep = f.number("time_step", w.timeStep);
  if (const std::optional<std::int64_t> seed = f.optionalInteger("seed")) {
    if (*seed < 0) {
      ctx.error("/seed", "out-of-range", "'seed' must not be negative");
    } else {
      w.seed = static_cast<std::uint64_t>(*seed);
    }
  }
  w.ambient = f.number("ambient", w.ambient);
  w.saccadesPerTick = f.integer("saccades_per_tick", w.saccadesPerTick);
  if (const Json* lights = f.array("lights")) {
    for (std::size_t i = 0; i < lights->size(); ++i) {
      Fields l((*lights)[i], pointerJoin("/lights", i), ctx, {"position", "color", "intensity"});
      Light light;
      light.position = l.vec3("position", light.position, true);
      light.color = l.vec3("color", light.color);
      light.intensity = l.number("intensity", light.intensity);
      light.extra = l.extra();
      w.lights.push_back(std::move(light));
    }
  }
  if (const Json* places = f.array("places")) {
    for (std::size_t i = 0; i < places->size(); ++i) {
      Fields p((*places)[i], pointerJoin("/places", i), ctx, {"name", "position", "heading"});
      Place place;
      place.name = p.string("name", "", true);
      place.position = p.vec3("position", place.position, true);
      place.heading = p.number("heading", 0.0);
      place.extra = p.extra();
      w.places.push_back(std::move(place));
    }
  }
  if (const Json* objects = f.array("objects")) {
    for (std::size_t i = 0; i < objects->size(); ++i) {
      Fields o((*objects)[i], pointerJoin("/objects", i), ctx,
               {"name", "file", "pose", "variables"});
      ObjectInstance inst;
      inst.name = o.string("name", "", true);
      inst.file = o.string("file", "", true);
      inst.pose = o.transform("pose");
      if (const Json* vars = o.object("variables")) {
        for (auto it = vars->begin(); it != vars->end(); ++it) {
          if (std::optional<Value> v = valueFromJson(it.value())) {
            inst.variables.emplace_back(it.key(), *v);
          } else {
            ctx.error(pointerJoin(o.pointerOf("variables"), it.key()), "wrong-type",
                      "a variable value must be a boolean, number or string");
          }
        }
      }
      inst.extra = o.extra();
      w.objects.push_back(std::move(inst));
    }
  }
  if (const Json* agents = f.array("agents")) {
    for (std::size_t i = 0; i < agents->size(); ++i) {
      const std::string pointer = pointerJoin("/agents", i);
      Fields a((*agents)[i], pointer, ctx, {"name", "body", "pose", "perception", "mission"});
      AgentSpec agent;
      agent.name = a.string("name", "", true);
      if (const Json* body = a.member("body")) {
        if (body->is_string() || body->is_object()) {
          agent.body = *body;
        } else {
          ctx.error(
              a.pointerOf("body"), "wrong-type",
              "'body' must be a preset name or an object, not " + detail::jsonKindName(*body));
        }
      } else {
        ctx.error(pointer, "missing-field", "missing required field 'body'");
      }
      agent.pose = a.transform("pose");
      if (const Json* p = a.object("perception"))
        agent.perception = readPerception(*p, a.pointerOf("perception"), ctx);
      agent.mission = a.string("mission");
      agent.extra = a.extra();
      w.agents.push_back(std::move(agent));
    }
  }
  w.extra = f.extra();
  result.world = std::move(w);
  return result;
}

WorldRead readWorldFile(const std::string& path, const ReadOptions& options) {
  WorldRead result;
  const std::optional<std::string> text =
      readTextFile(path, options.maxFileBytes, result.diagnostics);
  if (!text) return result;
  return readWorldText(*text, path, options);
}

std::string writeWorld(const WorldSpec& w) {
  OJson root = OJson::object();
  root["format"] = kWorldFormatName;
  root["version"] = kWorldFormatVersion;
  if (!w.name.empty()) root["name"] = w.name;
  root["time_step"] = w.timeStep;
  root["seed"] = w.seed;
  root["ambient"] = w.ambient;
  if (w.saccadesPerTick != 0) root["saccades_per_tick"] = w.saccadesPerTick;  // when set
  OJson lights = OJson::array();
  for (const Light& l : w.lights) {
    OJson j = {
        {"position", toJson(l.position)}, {"color", toJson(l.color)}, {"intensity", l.intensity}};
    detail::appendExtra(j, l.extra);
    lights.push_back(std::move(j));
  }
  root["lights"] = std::move(lights);
  OJson places = OJson::array();
  for (const Place& p : w.places) {
    OJson j = {{"name", p.name}, {"position", toJson(p.position)}, {"heading", p.heading}};
    detail::appendExtra(j, p.extra);
    places.push_back(std::move(j));
  }
  root["places"] = std::move(places);
  OJson objects = OJson::array();
  for (const ObjectInstance& o : w.objects) {
    OJson j = {{"name", o.name}, {"file", o.file}, {"pose", toJson(o.pose)}};
    if (!o.variables.empty()) {
      OJson vars = OJson::object();
      for (const auto& [name, value] : o.variables)
        vars[name] = std::visit([](const auto& x) { return OJson(x); }, value);
      j["variables"] = std::move(vars);
    }
    detail::appendExtra(j, o.extra);
    objects.push_back(std::move(j));
  }
  root["objects"] = std::move(objects);
  OJson agents = OJson::array();
  for (const AgentSpec& a : w.agents) {
    OJson j = OJson::object();
    j["name"] = a.name;
    j["body"] = OJson::parse(a.body.dump());
    j["pose"] = toJson(a.pose);
    const PerceptionSettings& p = a.perception;
    OJson per = {{"perceiver", p.perceiver},
                 {"retina", p.retina},
                 {"width", p.width},
                 {"height", p.height},
                 {"field_of_view", p.fieldOfView},
                 {"noise", p.noise},
                 {"range", p.range}};
    if (!p.model.empty()) per["model"] = p.model;
    per["confidence"] = p.confidence;
    per["odometry_noise"] = p.odometryNoise;
    // The visual memory's pacing, written when it is not the default (files before it stay
    // as they were).
    const PerceptionSettings defaults;
    if (p.memory != defaults.memory) per["memory"] = p.memory;
    if (p.refresh != defaults.refresh) per["refresh"] = p.refresh;
    if (p.saccadeInterval != defaults.saccadeInterval) per["saccade_interval"] = p.saccadeInterval;
    detail::appendExtra(per, p.extra);
    j["perception"] = std::move(per);
    if (!a.mission.empty()) j["mission"] = a.mission;
    detail::appendExtra(j, a.extra);
    agents.push_back(std::move(j));
  }
  root["agents"] = std::move(agents);
  detail::appendExtra(root, w.extra);
  return detail::dumpCanonical(root);
}

Diagnostics saveWorld(const WorldSpec& world, const std::string& path) {
  return writeFileAtomic(path, writeWorld(world));
}

bool Light::operator==(const Light& o) const {
  return position == o.position && color == o.color && intensity == o.intensity && extra == o.extra;
}
bool Place::operator==(const Place& o) const {
  return name == o.name && position == o.position && heading == o.heading && extra == o.extra;
}
bool ObjectInstance::operator==(const ObjectInstance& o) const {
  return name == o.name && file == o.file && pose == o.pose && variables == o.variables &&
         extra == o.extra;
}
bool PerceptionSettings::operator==(const PerceptionSettings& o) const {
  return perceiver == o.perceiver && retina == o.retina && width == o.width && height == o.height &&
         fieldOfView == o.fieldOfView && noise == o.noise && range == o.range && model == o.model &&
         confidence == o.confidence && odometryNoise == o.odometryNoise && memory == o.memory &&
         refresh == o.refresh && saccadeInterval == o.saccadeInterval && extra == o.extra;
}
bool AgentSpec::operator==(const AgentSpec& o) const {
  return name == o.name && body == o.body && pose == o.pose && perception == o.perception &&
         mission == o.mission && extra == o.extra;
}
bool WorldSpec::operator==(const WorldSpec& o) const {
  return version == o.version && name == o.name && timeStep == o.timeStep && seed == o.seed &&
         ambient == o.ambient && saccadesPerTick == o.saccadesPerTick && lights == o.lights &&
         places == o.places && objects == o.objects && agents == o.agents && extra == o.extra;
}

}  // namespace somod::formats
