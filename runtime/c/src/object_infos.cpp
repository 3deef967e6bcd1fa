// The C info structs of an object's eight feature classes, built once per handle.
#include "handles.h"
#include "somod/formats/behaviour_text.h"

namespace somod::c {

namespace f = somod::formats;

somod_transform toC(const f::Transform& t) {
  somod_transform out{};
  copy3(t.translation, out.translation);
  copy3(t.rpy, out.rpy);
  return out;
}

somod_value toC(const f::Value& value) {
  somod_value out{};
  out.string = "";
  if (const bool* b = std::get_if<bool>(&value)) {
    out.type = SOMOD_VALUE_BOOL;
    out.boolean = *b ? 1 : 0;
  } else if (const std::int64_t* i = std::get_if<std::int64_t>(&value)) {
    out.type = SOMOD_VALUE_INT;
    out.integer = *i;
    out.real = static_cast<double>(*i);
  } else if (const double* d = std::get_if<double>(&value)) {
    out.type = SOMOD_VALUE_FLOAT;
    out.real = *d;
  } else {
    out.type = SOMOD_VALUE_STRING;
    out.string = std::get<std::string>(value).c_str();
  }
  return out;
}

somod_hand toC(f::Hand hand) {
  switch (hand) {
    case f::Hand::Left:
      return SOMOD_HAND_LEFT;
    case f::Hand::Right:
      return SOMOD_HAND_RIGHT;
    case f::Hand::Any:
      return SOMOD_HAND_ANY;
  }
  return SOMOD_HAND_ANY;
}

void copy3(const Eigen::Vector3d& v, double out[3]) {
  for (int i = 0; i < 3; ++i) out[i] = v[i];
}

namespace {

somod_part partInfo(const f::Part& p) {
  somod_part out{};
  out.name = p.name.c_str();
  out.parent = p.parent.c_str();
  const f::Geometry& g = p.geometry;
  out.geometry = g.kind == f::Geometry::Kind::Mesh ? SOMOD_GEOMETRY_MESH : SOMOD_GEOMETRY_PRIMITIVE;
  out.primitive = g.kind == f::Geometry::Kind::Mesh ? "" : f::primitiveName(g.primitive);
  copy3(g.size, out.size);
  out.radius = g.radius;
  out.height = g.height;
  out.sides = g.sides;
  out.mesh = g.mesh.c_str();
  out.node = g.node.c_str();
  out.transform = toC(p.transform);
  out.mass = p.mass;
  out.has_center_of_mass = p.centerOfMass ? 1 : 0;
  copy3(p.centerOfMass.value_or(Eigen::Vector3d::Zero()), out.center_of_mass);
  copy3(p.material.color, out.color);
  out.ambient = p.material.ambient;
  out.diffuse = p.material.diffuse;
  out.specular = p.material.specular;
  out.shininess = p.material.shininess;
  return out;
}

somod_action actionInfo(const f::Action& a) {
  somod_action out{};
  out.name = a.name.c_str();
  out.part = a.part.c_str();
  out.type = f::actionTypeName(a.type);
  copy3(a.axis, out.axis);
  copy3(a.pivot, out.pivot);
  out.min = a.min;
  out.max = a.max;
  out.initial = a.initial;
  out.speed = a.speed;
  return out;
}

void addCommand(const f::Command& c, ObjectInfos& infos) {
  infos.commands.push_back(
      {c.name.c_str(), c.description.c_str(), c.parameters.size(), c.moves.size()});
  std::vector<somod_command_parameter>& params = infos.parameters.emplace_back();
  for (const f::CommandParameter& p : c.parameters)
    params.push_back({p.name.c_str(), p.min, p.max, p.defaultValue});
  std::vector<somod_command_move>& moves = infos.moves.emplace_back();
  for (const f::CommandMove& m : c.moves)
    moves.push_back({m.action.c_str(), m.to ? 1 : 0, m.to.value_or(0.0), m.toParameter.c_str(),
                     m.speed ? 1 : 0, m.speed.value_or(0.0)});
}

somod_position positionInfo(const f::Position& p) {
  somod_position out{};
  out.name = p.name.c_str();
  out.transform = toC(p.transform);
  copy3(p.approach, out.approach);
  out.capacity = p.capacity;
  out.part = p.part.c_str();
  return out;
}

somod_gesture gestureInfo(const f::Gesture& g) {
  somod_gesture out{};
  out.name = g.name.c_str();
  out.hand = toC(g.hand);
  out.posture = g.posture.name.c_str();
  out.joint_count = g.posture.joints.size();
  out.joints = g.posture.joints.data();
  out.part = g.part.c_str();
  copy3(g.site, out.site);
  copy3(g.approach, out.approach);
  return out;
}

void addVariable(const f::Variable& v, ObjectInfos& infos) {
  std::vector<const char*>& values = infos.variableValues.emplace_back();
  for (const std::string& s : v.values) values.push_back(s.c_str());
  somod_variable out{};
  out.name = v.name.c_str();
  out.type = static_cast<somod_variable_type>(v.type);
  out.initial = toC(v.initial);
  out.has_min = v.min ? 1 : 0;
  out.has_max = v.max ? 1 : 0;
  out.min = v.min.value_or(0.0);
  out.max = v.max.value_or(0.0);
  out.value_count = values.size();
  out.values = values.data();
  out.description = v.description.c_str();
  infos.variables.push_back(out);
}

void addBehaviour(const f::Behaviour& b, ObjectInfos& infos) {
  TextStore& texts = infos.texts;
  // Infos point into the inner vectors' buffers, which stay put when the outer ones grow.
  InstructionInfos& list = infos.instructions.emplace_back();
  for (const f::Instruction& in : b.instructions) {
    std::vector<const char*>& names = list.argumentNames.emplace_back();
    std::vector<double>& values = list.argumentValues.emplace_back();
    for (const f::Argument& a : in.arguments) {
      names.push_back(a.name.c_str());
      values.push_back(a.value);
    }
    somod_instruction out{};
    out.op = f::opName(in.op);
    out.agent_side = f::isAgentOp(in.op) ? 1 : 0;
    out.target = in.target.c_str();
    out.condition = in.condition ? texts.keep(f::printCondition(*in.condition)) : "";
    out.has_timeout = in.timeout ? 1 : 0;
    out.timeout = in.timeout.value_or(0.0);
    out.mode = f::setModeText(in.mode);
    out.value = toC(in.value);
    out.wait = in.wait ? 1 : 0;
    out.seconds = in.seconds;
    out.hand = toC(in.hand);
    out.argument_count = names.size();
    out.argument_names = names.data();
    out.argument_values = values.data();
    out.text = texts.keep(f::printInstruction(in));
    list.items.push_back(out);
  }
  somod_behaviour out{};
  out.name = b.name.c_str();
  out.description = b.description.c_str();
  out.capacity = b.capacity;
  out.precondition = b.precondition ? texts.keep(f::printCondition(*b.precondition)) : "";
  out.instruction_count = b.instructions.size();
  out.text = texts.keep(f::printBehaviour(b));
  infos.behaviours.push_back(out);
}

}  // namespace

void buildObjectInfos(const f::SmartObject& object, ObjectInfos& infos) {
  const f::Description& d = object.description;
  for (const std::string& t : d.tags) infos.tags.push_back(t.c_str());
  infos.description = {d.name.c_str(),         d.className.c_str(),  d.purpose.c_str(),
                       d.designIntent.c_str(), d.text.c_str(),       infos.tags.size(),
                       infos.tags.data(),      d.perceptible ? 1 : 0};
  for (const f::Part& p : object.parts) infos.parts.push_back(partInfo(p));
  for (const f::Action& a : object.actions) infos.actions.push_back(actionInfo(a));
  for (const f::Command& c : object.commands) addCommand(c, infos);
  for (const f::Position& p : object.positions) infos.positions.push_back(positionInfo(p));
  for (const f::Gesture& g : object.gestures) infos.gestures.push_back(gestureInfo(g));
  for (const f::Variable& v : object.variables) addVariable(v, infos);
  for (const f::Behaviour& b : object.behaviours) addBehaviour(b, infos);
}

}  // namespace somod::c
