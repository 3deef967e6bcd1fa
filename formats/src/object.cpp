#include "somod/formats/object.h"

#include <algorithm>

namespace somod::formats {

const char* primitiveName(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::Box:
      return "box";
    case PrimitiveKind::Sphere:
      return "sphere";
    case PrimitiveKind::Cylinder:
      return "cylinder";
    case PrimitiveKind::Cone:
      return "cone";
    case PrimitiveKind::Prism:
      return "prism";
  }
  return "box";
}

std::optional<PrimitiveKind> parsePrimitive(std::string_view text) {
  for (PrimitiveKind k : {PrimitiveKind::Box, PrimitiveKind::Sphere, PrimitiveKind::Cylinder,
                          PrimitiveKind::Cone, PrimitiveKind::Prism})
    if (text == primitiveName(k)) return k;
  return std::nullopt;
}

const char* actionTypeName(ActionType type) {
  return type == ActionType::Rotation ? "rotation" : "translation";
}

std::optional<ActionType> parseActionType(std::string_view text) {
  if (text == "rotation") return ActionType::Rotation;
  if (text == "translation") return ActionType::Translation;
  return std::nullopt;
}

bool Description::operator==(const Description& o) const {
  return name == o.name && className == o.className && purpose == o.purpose &&
         designIntent == o.designIntent && text == o.text && tags == o.tags &&
         perceptible == o.perceptible && extra == o.extra;
}

bool Geometry::operator==(const Geometry& o) const {
  if (kind != o.kind || extra != o.extra) return false;
  if (kind == Kind::Mesh) return mesh == o.mesh && node == o.node;
  if (primitive != o.primitive) return false;
  switch (primitive) {
    case PrimitiveKind::Box:
      return size == o.size;
    case PrimitiveKind::Sphere:
      return radius == o.radius;
    case PrimitiveKind::Prism:
      return sides == o.sides && radius == o.radius && height == o.height;
    default:
      return radius == o.radius && height == o.height;
  }
}

bool Part::operator==(const Part& o) const {
  return name == o.name && geometry == o.geometry && transform == o.transform &&
         parent == o.parent && mass == o.mass && centerOfMass == o.centerOfMass &&
         material == o.material && extra == o.extra;
}

bool Action::operator==(const Action& o) const {
  return name == o.name && part == o.part && type == o.type && axis == o.axis && pivot == o.pivot &&
         min == o.min && max == o.max && initial == o.initial && speed == o.speed &&
         extra == o.extra;
}

bool CommandParameter::operator==(const CommandParameter& o) const {
  return name == o.name && min == o.min && max == o.max && defaultValue == o.defaultValue &&
         extra == o.extra;
}

bool CommandMove::operator==(const CommandMove& o) const {
  return action == o.action && to == o.to && toParameter == o.toParameter && speed == o.speed &&
         extra == o.extra;
}

bool Command::operator==(const Command& o) const {
  return name == o.name && description == o.description && parameters == o.parameters &&
         moves == o.moves && extra == o.extra;
}

bool Position::operator==(const Position& o) const {
  return name == o.name && transform == o.transform && approach == o.approach &&
         capacity == o.capacity && part == o.part && extra == o.extra;
}

bool Gesture::operator==(const Gesture& o) const {
  return name == o.name && hand == o.hand && posture == o.posture && part == o.part &&
         site == o.site && approach == o.approach && extra == o.extra;
}

bool Variable::operator==(const Variable& o) const {
  return name == o.name && type == o.type && initial == o.initial && min == o.min && max == o.max &&
         values == o.values && description == o.description && extra == o.extra;
}

bool SmartObject::operator==(const SmartObject& o) const {
  return version == o.version && description == o.description && parts == o.parts &&
         actions == o.actions && commands == o.commands && positions == o.positions &&
         gestures == o.gestures && variables == o.variables && behaviours == o.behaviours &&
         extra == o.extra;
}

namespace {
template <typename T>
const T* findByName(const std::vector<T>& items, std::string_view name) {
  const auto it =
      std::find_if(items.begin(), items.end(), [&](const T& item) { return item.name == name; });
  return it == items.end() ? nullptr : &*it;
}
}  // namespace

const Part* SmartObject::findPart(std::string_view n) const {
  return findByName(parts, n);
}
const Action* SmartObject::findAction(std::string_view n) const {
  return findByName(actions, n);
}
const Command* SmartObject::findCommand(std::string_view n) const {
  return findByName(commands, n);
}
const Position* SmartObject::findPosition(std::string_view n) const {
  return findByName(positions, n);
}
const Gesture* SmartObject::findGesture(std::string_view n) const {
  return findByName(gestures, n);
}
const Variable* SmartObject::findVariable(std::string_view n) const {
  return findByName(variables, n);
}
const Behaviour* SmartObject::findBehaviour(std::string_view n) const {
  return findByName(behaviours, n);
}

}  // namespace somod::formats
