// The object validator: names, parts, actions, commands, positions, gestures, variables.
// Behaviours are checked in validator_behaviours.cpp.
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "somod/formats/suggest.h"
#include "validator_context.h"

namespace somod::formats {

namespace detail {

void Validation::unknown(const std::string& pointer, const char* kind, const std::string& name,
                         const std::vector<std::string>& candidates) {
  error(pointer, "unknown-reference", std::string("unknown ") + kind + " '" + name + "'",
        didYouMean(name, candidates));
}

}  // namespace detail

namespace {

using detail::namesOf;
using detail::Validation;

constexpr double kTiny = 1e-9;

template <typename T>
void checkNames(Validation& v, const std::vector<T>& items, const char* list, const char* kind) {
  std::map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string pointer = std::string("/") + list + "/" + std::to_string(i) + "/name";
    const std::string& name = items[i].name;
    if (!isIdentifier(name)) {
      v.error(pointer, "bad-name",
              std::string(kind) + " name '" + name +
                  "' must be an identifier (letters, digits and _, not starting with a digit)");
      continue;
    }
    const auto [it, inserted] = seen.emplace(name, i);
    if (!inserted) {
      v.error(pointer, "duplicate-name",
              std::string("duplicate ") + kind + " name '" + name + "' (first at " + list + "/" +
                  std::to_string(it->second) + ")");
    }
  }
}

bool unitInterval(double x) { return x >= 0.0 && x <= 1.0; }

void checkDirection(Validation& v, const std::string& pointer, const Vec3& d, const char* what) {
  if (d.norm() < kTiny) v.error(pointer, "zero-vector", std::string(what) + " must not be a zero vector");
}

void checkParts(Validation& v) {
  const SmartObject& o = v.object;
  const std::vector<std::string> names = namesOf(o.parts);
  const std::filesystem::path base =
      o.source.path.empty() ? std::filesystem::path() : std::filesystem::path(o.source.path).parent_path();
  for (std::size_t i = 0; i < o.parts.size(); ++i) {
    const Part& p = o.parts[i];
    const std::string ptr = "/parts/" + std::to_string(i);
    if (!p.parent.empty() && o.findPart(p.name) == &p) {  // duplicates are reported already
      if (o.findPart(p.parent) == nullptr) {
        v.unknown(ptr + "/parent", "parent part", p.parent, names);
      } else {
        // Walk up the chain; more steps than parts means a cycle.
        std::string at = p.parent;
        for (std::size_t steps = 0; !at.empty(); ++steps) {
          if (at == p.name || steps > o.parts.size()) {
            v.error(ptr + "/parent", "parent-cycle", "part '" + p.name + "' is its own ancestor");
            break;
          }
          const Part* up = o.findPart(at);
          at = up != nullptr ? up->parent : std::string();
        }
      }
    }
    if (p.mass < 0.0) v.error(ptr + "/mass", "out-of-range", "mass must be >= 0 kg");
    const Geometry& g = p.geometry;
    const std::string gp = ptr + "/geometry";
    if (g.kind == Geometry::Kind::Mesh) {
      if (g.mesh.empty()) {
        v.error(gp + "/mesh", "missing-file", "mesh path is empty");
      } else if (v.options.checkFiles && !o.source.path.empty()) {
        std::error_code ec;
        const std::filesystem::path file = base / g.mesh;
        if (!std::filesystem::is_regular_file(file, ec))
          v.error(gp + "/mesh", "missing-file", "mesh file '" + g.mesh + "' does not exist (looked for " +
                                                    file.lexically_normal().string() + ")");
      }
    } else {
      switch (g.primitive) {
        case PrimitiveKind::Box:
          if (!(g.size.array() > 0.0).all())
            v.error(gp + "/size", "out-of-range", "box edge lengths must be > 0 m");
          break;
        case PrimitiveKind::Sphere:
          if (!(g.radius > 0.0)) v.error(gp + "/radius", "out-of-range", "radius must be > 0 m");
          break;
        case PrimitiveKind::Prism:
          if (g.sides < 3 || g.sides > 64)
            v.error(gp + "/sides", "out-of-range", "a prism has 3 to 64 sides");
          [[fallthrough]];
        case PrimitiveKind::Cylinder:
        case PrimitiveKind::Cone:
          if (!(g.radius > 0.0)) v.error(gp + "/radius", "out-of-range", "radius must be > 0 m");
          if (!(g.height > 0.0)) v.error(gp + "/height", "out-of-range", "height must be > 0 m");
          break;
      }
    }
    const Material& m = p.material;
    const std::string mp = ptr + "/material";
    if (!((m.color.array() >= 0.0).all() && (m.color.array() <= 1.0).all()))
      v.error(mp + "/color", "out-of-range", "colour components must be in [0, 1]");
    if (!unitInterval(m.ambient)) v.error(mp + "/ambient", "out-of-range", "ambient must be in [0, 1]");
    if (!unitInterval(m.diffuse)) v.error(mp + "/diffuse", "out-of-range", "diffuse must be in [0, 1]");
    if (!unitInterval(m.specular)) v.error(mp + "/specular", "out-of-range", "specular must be in [0, 1]");
    if (!(m.shininess >= 1.0)) v.error(mp + "/shininess", "out-of-range", "shininess must be >= 1");
  }
}

void checkActions(Validation& v) {
  const SmartObject& o = v.object;
  for (std::size_t i = 0; i < o.actions.size(); ++i) {
    const Action& a = o.actions[i];
    const std::string ptr = "/actions/" + std::to_string(i);
    if (o.findPart(a.part) == nullptr) v.unknown(ptr + "/part", "part", a.part, namesOf(o.parts));
    checkDirection(v, ptr + "/axis", a.axis, "the action axis");
    const char* unit = a.type == ActionType::Rotation ? "rad" : "m";
    if (a.min > a.max) {
      v.error(ptr + "/range", "bad-range", "range minimum is greater than its maximum");
    } else if (a.min == a.max) {
      v.warning(ptr + "/range", "empty-range", "the range is empty: the action cannot move");
    }
    if (a.type == ActionType::Rotation && a.max - a.min > 2.0 * M_PI + kTiny)
      v.warning(ptr + "/range", "wide-range", "the rotation range spans more than one turn");
    if (a.min <= a.max && (a.initial < a.min || a.initial > a.max))
      v.error(ptr + "/initial", "out-of-range", "initial value is outside the range [" +
                                                   formatReal(a.min) + ", " + formatReal(a.max) + "] " + unit);
    if (!(a.speed > 0.0))
      v.error(ptr + "/speed", "out-of-range", std::string("speed must be > 0 ") + unit + "/s");
  }
}

void checkCommands(Validation& v) {
  const SmartObject& o = v.object;
  for (std::size_t i = 0; i < o.commands.size(); ++i) {
    const Command& c = o.commands[i];
    const std::string ptr = "/commands/" + std::to_string(i);
    checkNames(v, c.parameters, ("commands/" + std::to_string(i) + "/parameters").c_str(), "parameter");
    std::set<std::string> used;
    for (std::size_t k = 0; k < c.parameters.size(); ++k) {
      const CommandParameter& p = c.parameters[k];
      const std::string pp = ptr + "/parameters/" + std::to_string(k);
      if (p.min > p.max) v.error(pp + "/range", "bad-range", "range minimum is greater than its maximum");
      if (p.defaultValue < p.min || p.defaultValue > p.max)
        v.error(pp + "/default", "out-of-range", "default is outside the parameter's range");
    }
    if (c.moves.empty()) v.error(ptr + "/moves", "empty", "command '" + c.name + "' moves nothing");
    for (std::size_t k = 0; k < c.moves.size(); ++k) {
      const CommandMove& m = c.moves[k];
      const std::string mp = ptr + "/moves/" + std::to_string(k);
      const Action* a = o.findAction(m.action);
      if (a == nullptr) {
        v.unknown(mp + "/action", "action", m.action, namesOf(o.actions));
        continue;
      }
      if (m.speed && !(*m.speed > 0.0)) v.error(mp + "/speed", "out-of-range", "speed must be > 0");
      if (!m.toParameter.empty()) {
        const auto it = std::find_if(c.parameters.begin(), c.parameters.end(),
                                     [&](const CommandParameter& p) { return p.name == m.toParameter; });
        if (it == c.parameters.end()) {
          v.unknown(mp + "/to", "parameter", m.toParameter, namesOf(c.parameters));
          continue;
        }
        used.insert(m.toParameter);
        if (it->min < a->min || it->max > a->max)
          v.error(mp + "/to", "out-of-range", "parameter '" + it->name +
                                                  "' allows values outside the range of action '" + a->name + "'");
      } else if (m.to && a->min <= a->max && (*m.to < a->min || *m.to > a->max)) {
        v.error(mp + "/to", "out-of-range", "target " + formatReal(*m.to) + " is outside the range [" +
                                                formatReal(a->min) + ", " + formatReal(a->max) +
                                                "] of action '" + a->name + "'");
      }
    }
    for (std::size_t k = 0; k < c.parameters.size(); ++k)
      if (!used.count(c.parameters[k].name))
        v.warning(ptr + "/parameters/" + std::to_string(k), "unused",
                  "parameter '" + c.parameters[k].name + "' is not used by any move");
  }
}

void checkPositionsAndGestures(Validation& v) {
  const SmartObject& o = v.object;
  for (std::size_t i = 0; i < o.positions.size(); ++i) {
    const Position& p = o.positions[i];
    const std::string ptr = "/positions/" + std::to_string(i);
    checkDirection(v, ptr + "/approach", p.approach, "the approach direction");
    if (p.capacity < 1) v.error(ptr + "/capacity", "out-of-range", "capacity must be at least 1");
    if (!p.part.empty() && o.findPart(p.part) == nullptr)
      v.unknown(ptr + "/part", "part", p.part, namesOf(o.parts));
  }
  for (std::size_t i = 0; i < o.gestures.size(); ++i) {
    const Gesture& g = o.gestures[i];
    const std::string ptr = "/gestures/" + std::to_string(i);
    if (o.findPart(g.part) == nullptr) v.unknown(ptr + "/part", "part", g.part, namesOf(o.parts));
    checkDirection(v, ptr + "/approach", g.approach, "the approach direction");
    if (!g.posture.name.empty()) {
      if (v.options.postures != nullptr && v.options.postures->find(g.posture.name) == nullptr)
        v.unknown(ptr + "/posture", "posture", g.posture.name, v.options.postures->names());
    } else if (g.posture.joints.size() != static_cast<std::size_t>(kPostureJoints)) {
      v.error(ptr + "/posture", "wrong-size",
              "a posture has " + std::to_string(kPostureJoints) + " joint angles, not " +
                  std::to_string(g.posture.joints.size()));
    }
  }
}

void checkVariables(Validation& v) {
  const SmartObject& o = v.object;
  for (std::size_t i = 0; i < o.variables.size(); ++i) {
    const Variable& var = o.variables[i];
    const std::string ptr = "/variables/" + std::to_string(i);
    const Value& init = var.initial;
    const bool numeric = var.type == VarType::Int || var.type == VarType::Float;
    bool typeOk = true;
    switch (var.type) {
      case VarType::Bool: typeOk = std::holds_alternative<bool>(init); break;
      case VarType::Int: typeOk = std::holds_alternative<std::int64_t>(init); break;
      case VarType::Float:
        typeOk = std::holds_alternative<double>(init) || std::holds_alternative<std::int64_t>(init);
        break;
      case VarType::String:
      case VarType::Enum: typeOk = std::holds_alternative<std::string>(init); break;
    }
    if (!typeOk)
      v.error(ptr + "/initial", "type-mismatch",
              std::string("initial value is ") + valueKindName(init) + " but the variable is " +
                  varTypeName(var.type));
    if (var.type == VarType::Enum) {
      if (var.values.empty()) v.error(ptr + "/values", "empty", "an enum needs at least one value");
      std::set<std::string> seen;
      for (std::size_t k = 0; k < var.values.size(); ++k) {
        const std::string& value = var.values[k];
        if (!isIdentifier(value))
          v.error(ptr + "/values/" + std::to_string(k), "bad-name",
                  "enum value '" + value + "' must be an identifier");
        if (!seen.insert(value).second)
          v.error(ptr + "/values/" + std::to_string(k), "duplicate-name", "duplicate enum value '" + value + "'");
      }
      if (typeOk && !seen.count(std::get<std::string>(init)))
        v.error(ptr + "/initial", "out-of-domain", "initial value '" + std::get<std::string>(init) +
                                                       "' is not one of the enum's values",
                didYouMean(std::get<std::string>(init), var.values));
    } else if (!var.values.empty()) {
      v.error(ptr + "/values", "misplaced", "only enum variables have 'values'");
    }
    if ((var.min || var.max) && !numeric)
      v.error(ptr + "/range", "misplaced", "only int and float variables have a 'range'");
    if (var.min && var.max && *var.min > *var.max)
      v.error(ptr + "/range", "bad-range", "range minimum is greater than its maximum");
    if (numeric && typeOk) {
      const double x = std::holds_alternative<double>(init) ? std::get<double>(init)
                                                            : static_cast<double>(std::get<std::int64_t>(init));
      if ((var.min && x < *var.min) || (var.max && x > *var.max))
        v.error(ptr + "/initial", "out-of-range", "initial value is outside the variable's range");
    }
  }
}

}  // namespace

Diagnostics validateObject(const SmartObject& object, const ValidateOptions& options) {
  Diagnostics out;
  Validation v(object, options, out);
  if (!isIdentifier(object.description.className))
    v.error("/description/class", "bad-name",
            "class '" + object.description.className + "' must be an identifier");
  if (object.description.name.empty())
    v.warning("/description/name", "empty", "the object has no display name");
  checkNames(v, object.parts, "parts", "part");
  checkNames(v, object.actions, "actions", "action");
  checkNames(v, object.commands, "commands", "command");
  checkNames(v, object.positions, "positions", "position");
  checkNames(v, object.gestures, "gestures", "gesture");
  checkNames(v, object.variables, "variables", "variable");
  checkNames(v, object.behaviours, "behaviours", "behaviour");
  if (object.parts.empty()) v.error("/parts", "empty", "an object needs at least one part");
  checkParts(v);
  checkActions(v);
  checkCommands(v);
  checkPositionsAndGestures(v);
  checkVariables(v);
  detail::validateBehaviours(v);
  return out;
}

}  // namespace somod::formats
