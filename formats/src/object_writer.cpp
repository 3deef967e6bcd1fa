// The canonical writer of object files: known members in a fixed order, then unknown ones.
#include "behaviour_json.h"
#include "canonical_json.h"
#include "somod/formats/io.h"
#include "writer_common.h"

namespace somod::formats {

namespace {

using detail::appendExtra;
using detail::OJson;
using detail::toJson;

OJson descriptionJson(const Description& d) {
  OJson out = OJson::object();
  out["name"] = d.name;
  out["class"] = d.className;
  if (!d.purpose.empty()) out["purpose"] = d.purpose;
  if (!d.designIntent.empty()) out["design_intent"] = d.designIntent;
  if (!d.text.empty()) out["text"] = d.text;
  if (!d.tags.empty()) out["tags"] = d.tags;
  if (!d.perceptible) out["perceptible"] = false;
  appendExtra(out, d.extra);
  return out;
}

OJson geometryJson(const Geometry& g) {
  OJson out = OJson::object();
  if (g.kind == Geometry::Kind::Mesh) {
    out["mesh"] = g.mesh;
    if (!g.node.empty()) out["node"] = g.node;
  } else {
    out["primitive"] = primitiveName(g.primitive);
    switch (g.primitive) {
      case PrimitiveKind::Box: out["size"] = toJson(g.size); break;
      case PrimitiveKind::Sphere: out["radius"] = g.radius; break;
      case PrimitiveKind::Prism: out["sides"] = g.sides; [[fallthrough]];
      case PrimitiveKind::Cylinder:
      case PrimitiveKind::Cone:
        out["radius"] = g.radius;
        out["height"] = g.height;
        break;
    }
  }
  appendExtra(out, g.extra);
  return out;
}

OJson partJson(const Part& p) {
  OJson out = OJson::object();
  out["name"] = p.name;
  if (!p.parent.empty()) out["parent"] = p.parent;
  out["geometry"] = geometryJson(p.geometry);
  out["transform"] = toJson(p.transform);
  out["mass"] = p.mass;
  if (p.centerOfMass) out["center_of_mass"] = toJson(*p.centerOfMass);
  out["material"] = toJson(p.material);
  appendExtra(out, p.extra);
  return out;
}

OJson actionJson(const Action& a) {
  OJson out = OJson::object();
  out["name"] = a.name;
  out["part"] = a.part;
  out["type"] = a.type == ActionType::Rotation ? "rotation" : "translation";
  out["axis"] = toJson(a.axis);
  if (a.type == ActionType::Rotation || !a.pivot.isZero(0)) out["pivot"] = toJson(a.pivot);
  out["range"] = {a.min, a.max};
  out["initial"] = a.initial;
  out["speed"] = a.speed;
  appendExtra(out, a.extra);
  return out;
}

OJson commandJson(const Command& c) {
  OJson out = OJson::object();
  out["name"] = c.name;
  if (!c.description.empty()) out["description"] = c.description;
  if (!c.parameters.empty()) {
    OJson params = OJson::array();
    for (const CommandParameter& p : c.parameters) {
      OJson j = {{"name", p.name}, {"range", {p.min, p.max}}, {"default", p.defaultValue}};
      appendExtra(j, p.extra);
      params.push_back(std::move(j));
    }
    out["parameters"] = std::move(params);
  }
  OJson moves = OJson::array();
  for (const CommandMove& m : c.moves) {
    OJson j = OJson::object();
    j["action"] = m.action;
    if (m.toParameter.empty()) {
      j["to"] = m.to.value_or(0.0);
    } else {
      j["to"] = m.toParameter;
    }
    if (m.speed) j["speed"] = *m.speed;
    appendExtra(j, m.extra);
    moves.push_back(std::move(j));
  }
  out["moves"] = std::move(moves);
  appendExtra(out, c.extra);
  return out;
}

OJson positionJson(const Position& p) {
  OJson out = OJson::object();
  out["name"] = p.name;
  out["transform"] = toJson(p.transform);
  out["approach"] = toJson(p.approach);
  out["capacity"] = p.capacity;
  if (!p.part.empty()) out["part"] = p.part;
  appendExtra(out, p.extra);
  return out;
}

OJson gestureJson(const Gesture& g) {
  OJson out = OJson::object();
  out["name"] = g.name;
  out["hand"] = handName(g.hand);
  if (g.posture.name.empty()) {
    out["posture"] = g.posture.joints;
  } else {
    out["posture"] = g.posture.name;
  }
  out["part"] = g.part;
  out["site"] = toJson(g.site);
  out["approach"] = toJson(g.approach);
  appendExtra(out, g.extra);
  return out;
}

OJson variableJson(const Variable& v) {
  OJson out = OJson::object();
  out["name"] = v.name;
  out["type"] = varTypeName(v.type);
  if (!v.values.empty() || v.type == VarType::Enum) out["values"] = v.values;
  if (v.min || v.max) out["range"] = {v.min.value_or(0.0), v.max.value_or(0.0)};
  out["initial"] = std::visit([](const auto& x) { return OJson(x); }, v.initial);
  if (!v.description.empty()) out["description"] = v.description;
  appendExtra(out, v.extra);
  return out;
}

template <typename T, typename F>
OJson list(const std::vector<T>& items, F toJsonOne) {
  OJson out = OJson::array();
  for (const T& item : items) out.push_back(toJsonOne(item));
  return out;
}

}  // namespace

std::string writeObject(const SmartObject& object) {
  OJson root = OJson::object();
  root["format"] = kObjectFormatName;
  root["version"] = kObjectFormatVersion;
  root["description"] = descriptionJson(object.description);
  root["parts"] = list(object.parts, partJson);
  root["actions"] = list(object.actions, actionJson);
  root["commands"] = list(object.commands, commandJson);
  root["positions"] = list(object.positions, positionJson);
  root["gestures"] = list(object.gestures, gestureJson);
  root["variables"] = list(object.variables, variableJson);
  root["behaviours"] = list(object.behaviours, detail::behaviourJson);
  appendExtra(root, object.extra);
  return detail::dumpCanonical(root);
}

Diagnostics saveObject(const SmartObject& object, const std::string& path) {
  return writeFileAtomic(path, writeObject(object));
}

}  // namespace somod::formats
