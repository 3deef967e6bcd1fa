// Conversions of smart objects: the eight feature classes and the object itself.
#include "convert.h"

#include <pybind11/stl.h>

namespace somod::python {

namespace f = somod::formats;

namespace {

py::object cls(const char* name) {
  return pyClass("objects", name);
}

// An enumeration field: one of the names, by a parser of the format library.
template <typename T, typename Parse>
T enumFromPy(const Fields& in, const char* name, Parse&& parse, const char* expected) {
  const std::string text = in.as<std::string>(name);
  const std::optional<T> value = parse(text);
  if (!value) throw py::value_error(in.at(name) + ": '" + text + "' is not " + expected);
  return *value;
}

py::object descriptionToPy(const f::Description& d) {
  return cls("Description")(d.name, d.className, d.purpose, d.designIntent, d.text, d.tags,
                            d.perceptible, jsonToPy(d.extra));
}

f::Description descriptionFromPy(py::handle value, const std::string& where) {
  const Fields in(value, where);
  f::Description d;
  d.name = in.as<std::string>("name");
  d.className = in.as<std::string>("class_name");
  d.purpose = in.as<std::string>("purpose");
  d.designIntent = in.as<std::string>("design_intent");
  d.text = in.as<std::string>("text");
  d.tags = in.strings("tags");
  d.perceptible = in.as<bool>("perceptible");
  d.extra = extraFromPy(in);
  return d;
}

py::object geometryToPy(const f::Geometry& g) {
  return cls("Geometry")(g.kind == f::Geometry::Kind::Mesh ? "mesh" : "primitive",
                         f::primitiveName(g.primitive), vec3ToPy(g.size), g.radius, g.height,
                         g.sides, g.mesh, g.node, jsonToPy(g.extra));
}

f::Geometry geometryFromPy(py::handle value, const std::string& where) {
  const Fields in(value, where);
  f::Geometry g;
  const std::string kind = in.as<std::string>("kind");
  if (kind != "primitive" && kind != "mesh")
    throw py::value_error(in.at("kind") + ": '" + kind + "' is not primitive or mesh");
  g.kind = kind == "mesh" ? f::Geometry::Kind::Mesh : f::Geometry::Kind::Primitive;
  g.primitive = enumFromPy<f::PrimitiveKind>(in, "primitive", f::parsePrimitive,
                                             "box, sphere, cylinder, cone or prism");
  g.size = vec3FromPy(in.get("size"), in.at("size"));
  g.radius = in.as<double>("radius");
  g.height = in.as<double>("height");
  g.sides = in.as<int>("sides");
  g.mesh = in.as<std::string>("mesh");
  g.node = in.as<std::string>("node");
  g.extra = extraFromPy(in);
  return g;
}

py::object materialToPy(const f::Material& m) {
  return cls("Material")(vec3ToPy(m.color), m.ambient, m.diffuse, m.specular, m.shininess,
                         jsonToPy(m.extra));
}

f::Material materialFromPy(py::handle value, const std::string& where) {
  const Fields in(value, where);
  f::Material m;
  m.color = vec3FromPy(in.get("color"), in.at("color"));
  m.ambient = in.as<double>("ambient");
  m.diffuse = in.as<double>("diffuse");
  m.specular = in.as<double>("specular");
  m.shininess = in.as<double>("shininess");
  m.extra = extraFromPy(in);
  return m;
}

py::object partToPy(const f::Part& p) {
  py::object com = p.centerOfMass ? py::object(vec3ToPy(*p.centerOfMass)) : py::none();
  return cls("Part")(p.name, geometryToPy(p.geometry), transformToPy(p.transform), p.parent, p.mass,
                     com, materialToPy(p.material), jsonToPy(p.extra));
}

f::Part partFromPy(py::handle value, const std::string& where) {
  const Fields in(value, where);
  f::Part p;
  p.name = in.as<std::string>("name");
  p.geometry = geometryFromPy(in.get("geometry"), in.at("geometry"));
  p.transform = transformFromPy(in.get("transform"), in.at("transform"));
  p.parent = in.as<std::string>("parent");
  p.mass = in.as<double>("mass");
  if (!in.get("center_of_mass").is_none())
    p.centerOfMass = vec3FromPy(in.get("center_of_mass"), in.at("center_of_mass"));
  p.material = materialFromPy(in.get("material"), in.at("material"));
  p.extra = extraFromPy(in);
  return p;
}

py::object actionToPy(const f::Action& a) {
  return cls("Action")(a.name, a.part, f::actionTypeName(a.type), vec3ToPy(a.axis),
                       vec3ToPy(a.pivot), a.min, a.max, a.initial, a.speed, jsonToPy(a.extra));
}

f::Action actionFromPy(py::handle value, const std::string& where) {
  const Fields in(value, where);
  f::Action a;
  a.name = in.as<std::string>("name");
  a.part = in.as<std::string>("part");
  a.type = enumFromPy<f::ActionType>(in, "type", f::parseActionType, "rotation or translation");
  a.axis = vec3FromPy(in.get("axis"), in.at("axis"));
  a.pivot = vec3FromPy(in.get("pivot"), in.at("pivot"));
  a.min = in.as<double>("min");
  a.max = in.as<double>("max");
  a.initial = in.as<double>("initial");
  a.speed = in.as<double>("speed");
  a.extra = extraFromPy(in);
  return a;
}

py::object commandToPy(const f::Command& c) {
  const py::object param = cls("CommandParameter"), move = cls("CommandMove");
  py::list params, moves;
  for (const f::CommandParameter& p : c.parameters)
    params.append(param(p.name, p.min, p.max, p.defaultValue, jsonToPy(p.extra)));
  for (const f::CommandMove& m : c.moves)
    moves.append(move(m.action, m.to ? py::cast(*m.to) : py::none(), m.toParameter,
                      m.speed ? py::cast(*m.speed) : py::none(), jsonToPy(m.extra)));
  return cls("Command")(c.name, c.description, params, moves, jsonToPy(c.extra));
}

f::Command commandFromPy(py::handle value, const std::string& where) {
  const Fields in(value, where);
  f::Command c;
  c.name = in.as<std::string>("name");
  c.description = in.as<std::string>("description");
  c.parameters = listFromPy<f::CommandParameter>(
      in.get("parameters"), in.at("parameters"), [](py::handle v, const std::string& w) {
        const Fields p(v, w);
        return f::CommandParameter{p.as<std::string>("name"), p.as<double>("min"),
                                   p.as<double>("max"), p.as<double>("default"), extraFromPy(p)};
      });
  c.moves = listFromPy<f::CommandMove>(
      in.get("moves"), in.at("moves"), [](py::handle v, const std::string& w) {
        const Fields m(v, w);
        return f::CommandMove{m.as<std::string>("action"), m.optionalNumber("to"),
                              m.as<std::string>("to_parameter"), m.optionalNumber("speed"),
                              extraFromPy(m)};
      });
  c.extra = extraFromPy(in);
  return c;
}

py::object positionToPy(const f::Position& p) {
  return cls("Position")(p.name, transformToPy(p.transform), vec3ToPy(p.approach), p.capacity,
                         p.part, jsonToPy(p.extra));
}

f::Position positionFromPy(py::handle value, const std::string& where) {
  const Fields in(value, where);
  f::Position p;
  p.name = in.as<std::string>("name");
  p.transform = transformFromPy(in.get("transform"), in.at("transform"));
  p.approach = vec3FromPy(in.get("approach"), in.at("approach"));
  p.capacity = in.as<int>("capacity");
  p.part = in.as<std::string>("part");
  p.extra = extraFromPy(in);
  return p;
}

py::object gestureToPy(const f::Gesture& g) {
  return cls("Gesture")(g.name, f::handName(g.hand), g.posture.name, g.posture.joints, g.part,
                        vec3ToPy(g.site), vec3ToPy(g.approach), jsonToPy(g.extra));
}

f::Gesture gestureFromPy(py::handle value, const std::string& where) {
  const Fields in(value, where);
  f::Gesture g;
  g.name = in.as<std::string>("name");
  g.hand = handFromPy(in, "hand");
  g.posture.name = in.as<std::string>("posture");
  g.posture.joints =
      listFromPy<double>(in.get("posture_joints"), in.at("posture_joints"), numberFromPy);
  g.part = in.as<std::string>("part");
  g.site = vec3FromPy(in.get("site"), in.at("site"));
  g.approach = vec3FromPy(in.get("approach"), in.at("approach"));
  g.extra = extraFromPy(in);
  return g;
}

py::object variableToPy(const f::Variable& v) {
  return cls("Variable")(
      v.name, f::varTypeName(v.type), valueToPy(v.initial), v.min ? py::cast(*v.min) : py::none(),
      v.max ? py::cast(*v.max) : py::none(), v.values, v.description, jsonToPy(v.extra));
}

f::Variable variableFromPy(py::handle value, const std::string& where) {
  const Fields in(value, where);
  f::Variable v;
  v.name = in.as<std::string>("name");
  v.type = enumFromPy<f::VarType>(in, "type", f::parseVarType, "bool, int, float, string or enum");
  v.initial = valueFromPy(in.get("initial"), in.at("initial"));
  v.min = in.optionalNumber("min");
  v.max = in.optionalNumber("max");
  v.values = in.strings("values");
  v.description = in.as<std::string>("description");
  v.extra = extraFromPy(in);
  return v;
}

}  // namespace

py::object objectToPy(const f::SmartObject& o) {
  py::object source = o.source.text ? py::cast(SourceRef{o.source.text}) : py::none();
  return cls("SmartObject")(
      descriptionToPy(o.description), listToPy(o.parts, partToPy), listToPy(o.actions, actionToPy),
      listToPy(o.commands, commandToPy), listToPy(o.positions, positionToPy),
      listToPy(o.gestures, gestureToPy), listToPy(o.variables, variableToPy),
      listToPy(o.behaviours, behaviourToPy), jsonToPy(o.extra), o.version, o.source.path, source);
}

f::SmartObject objectFromPy(py::handle value) {
  const Fields in(value, "object");
  f::SmartObject o;
  o.description = descriptionFromPy(in.get("description"), in.at("description"));
  o.parts = listFromPy<f::Part>(in.get("parts"), in.at("parts"), partFromPy);
  o.actions = listFromPy<f::Action>(in.get("actions"), in.at("actions"), actionFromPy);
  o.commands = listFromPy<f::Command>(in.get("commands"), in.at("commands"), commandFromPy);
  o.positions = listFromPy<f::Position>(in.get("positions"), in.at("positions"), positionFromPy);
  o.gestures = listFromPy<f::Gesture>(in.get("gestures"), in.at("gestures"), gestureFromPy);
  o.variables = listFromPy<f::Variable>(in.get("variables"), in.at("variables"), variableFromPy);
  o.behaviours =
      listFromPy<f::Behaviour>(in.get("behaviours"), in.at("behaviours"), behaviourFromPy);
  o.extra = extraFromPy(in);
  o.source.path = in.as<std::string>("path");
  py::object source = in.get("source");
  if (py::isinstance<SourceRef>(source)) o.source.text = source.cast<SourceRef>().text;
  return o;
}

}  // namespace somod::python
