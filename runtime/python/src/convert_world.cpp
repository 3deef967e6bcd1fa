// Conversions of worlds: lights, places, object instances, agents, the world itself.
#include "convert.h"

namespace somod::python {

namespace f = somod::formats;

namespace {

py::object cls(const char* name) {
  return pyClass("worlds", name);
}

py::object lightToPy(const f::Light& l) {
  return cls("Light")(vec3ToPy(l.position), vec3ToPy(l.color), l.intensity, jsonToPy(l.extra));
}

f::Light lightFromPy(py::handle value, const std::string& where) {
  const Fields in(value, where);
  f::Light l;
  l.position = vec3FromPy(in.get("position"), in.at("position"));
  l.color = vec3FromPy(in.get("color"), in.at("color"));
  l.intensity = in.as<double>("intensity");
  l.extra = extraFromPy(in);
  return l;
}

py::object placeToPy(const f::Place& p) {
  return cls("Place")(p.name, vec3ToPy(p.position), p.heading, jsonToPy(p.extra));
}

f::Place placeFromPy(py::handle value, const std::string& where) {
  const Fields in(value, where);
  f::Place p;
  p.name = in.as<std::string>("name");
  p.position = vec3FromPy(in.get("position"), in.at("position"));
  p.heading = in.as<double>("heading");
  p.extra = extraFromPy(in);
  return p;
}

py::object instanceToPy(const f::ObjectInstance& o) {
  py::dict variables;
  for (const auto& [name, value] : o.variables) variables[py::str(name)] = valueToPy(value);
  return cls("ObjectInstance")(o.name, o.file, transformToPy(o.pose), variables, jsonToPy(o.extra));
}

f::ObjectInstance instanceFromPy(py::handle value, const std::string& where) {
  const Fields in(value, where);
  f::ObjectInstance o;
  o.name = in.as<std::string>("name");
  o.file = in.as<std::string>("file");
  o.pose = transformFromPy(in.get("pose"), in.at("pose"));
  py::object variables = in.get("variables");
  if (!py::isinstance<py::dict>(variables)) typeError(in.at("variables"), "a dict", variables);
  for (auto [key, v] : py::reinterpret_borrow<py::dict>(variables)) {
    if (!py::isinstance<py::str>(key)) typeError(in.at("variables") + " key", "a str", key);
    const std::string name = key.cast<std::string>();
    o.variables.emplace_back(name, valueFromPy(v, in.at("variables") + "['" + name + "']"));
  }
  o.extra = extraFromPy(in);
  return o;
}

py::object perceptionToPy(const f::PerceptionSettings& p) {
  return cls("Perception")(p.perceiver, p.retina, p.width, p.height, p.fieldOfView, p.noise,
                           p.range, p.model, p.confidence, p.odometryNoise, p.memory, p.refresh,
                           p.saccadeInterval, jsonToPy(p.extra));
}

f::PerceptionSettings perceptionFromPy(py::handle value, const std::string& where) {
  const Fields in(value, where);
  f::PerceptionSettings p;
  p.perceiver = in.as<std::string>("perceiver");
  p.retina = in.as<std::string>("retina");
  p.width = in.as<int>("width");
  p.height = in.as<int>("height");
  p.fieldOfView = in.as<double>("field_of_view");
  p.noise = in.as<double>("noise");
  p.range = in.as<double>("range");
  p.model = in.as<std::string>("model");
  p.confidence = in.as<double>("confidence");
  p.odometryNoise = in.as<double>("odometry_noise");
  p.memory = in.as<double>("memory");
  p.refresh = in.as<double>("refresh");
  p.saccadeInterval = in.as<double>("saccade_interval");
  p.extra = extraFromPy(in);
  return p;
}

py::object agentToPy(const f::AgentSpec& a) {
  return cls("Agent")(a.name, jsonToPy(a.body), transformToPy(a.pose), perceptionToPy(a.perception),
                      a.mission, jsonToPy(a.extra));
}

f::AgentSpec agentFromPy(py::handle value, const std::string& where) {
  const Fields in(value, where);
  f::AgentSpec a;
  a.name = in.as<std::string>("name");
  py::object body = in.get("body");
  if (!py::isinstance<py::str>(body) && !py::isinstance<py::dict>(body))
    typeError(in.at("body"), "a str or a dict", body);
  a.body = jsonFromPy(body, in.at("body"));
  a.pose = transformFromPy(in.get("pose"), in.at("pose"));
  a.perception = perceptionFromPy(in.get("perception"), in.at("perception"));
  a.mission = in.as<std::string>("mission");
  a.extra = extraFromPy(in);
  return a;
}

}  // namespace

py::object worldToPy(const f::WorldSpec& w) {
  py::object source = w.source.text ? py::cast(SourceRef{w.source.text}) : py::none();
  return cls("World")(w.name, w.timeStep, w.seed, w.ambient, w.saccadesPerTick,
                      listToPy(w.lights, lightToPy), listToPy(w.places, placeToPy),
                      listToPy(w.objects, instanceToPy), listToPy(w.agents, agentToPy),
                      jsonToPy(w.extra), w.version, w.source.path, source);
}

f::WorldSpec worldFromPy(py::handle value) {
  const Fields in(value, "world");
  f::WorldSpec w;
  w.name = in.as<std::string>("name");
  w.timeStep = in.as<double>("time_step");
  const std::int64_t seed = in.as<std::int64_t>("seed");
  if (seed < 0) throw py::value_error(in.at("seed") + ": must be >= 0");
  w.seed = static_cast<std::uint64_t>(seed);
  w.ambient = in.as<double>("ambient");
  w.saccadesPerTick = in.as<int>("saccades_per_tick");
  w.lights = listFromPy<f::Light>(in.get("lights"), in.at("lights"), lightFromPy);
  w.places = listFromPy<f::Place>(in.get("places"), in.at("places"), placeFromPy);
  w.objects = listFromPy<f::ObjectInstance>(in.get("objects"), in.at("objects"), instanceFromPy);
  w.agents = listFromPy<f::AgentSpec>(in.get("agents"), in.at("agents"), agentFromPy);
  w.extra = extraFromPy(in);
  w.source.path = in.as<std::string>("path");
  py::object source = in.get("source");
  if (py::isinstance<SourceRef>(source)) w.source.text = source.cast<SourceRef>().text;
  return w;
}

}  // namespace somod::python
