// One smart object definition to its compiled model: parts ordered parents first, names
// resolved to indices, geometry loaded, postures looked up.
#include <functional>

#include "compile_internal.h"
#include "somod/formats/behaviour_text.h"
#include "somod/formats/validator.h"

namespace somod::runtime {

namespace {

using formats::Condition;
using formats::Op;

template <typename T>
int indexOf(const std::vector<T>& items, const std::string& name) {
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<int>(i);
  return -1;
}

CondModel compileCondition(const Condition& c, const formats::SmartObject& o) {
  CondModel out;
  out.kind = c.kind;
  out.op = c.op;
  out.value = c.value;
  out.variable = indexOf(o.variables, c.variable);
  for (const Condition& sub : c.operands) out.operands.push_back(compileCondition(sub, o));
  return out;
}

InstrModel compileInstruction(const formats::Instruction& in, const formats::SmartObject& o,
                              const std::vector<int>& partIndex) {
  InstrModel out;
  out.op = in.op;
  out.timeout = in.timeout;
  out.mode = in.mode;
  out.value = in.value;
  out.wait = in.wait;
  out.seconds = in.seconds;
  out.hand = in.hand;
  if (in.condition) {
    out.condition = compileCondition(*in.condition, o);
    out.conditionText = formats::printCondition(*in.condition);
  }
  auto part = [&](const std::string& name) {
    const int i = indexOf(o.parts, name);
    return i < 0 ? -1 : partIndex[static_cast<std::size_t>(i)];
  };
  switch (in.op) {
    case Op::Set:
      out.target = indexOf(o.variables, in.target);
      break;
    case Op::Play: {
      out.target = indexOf(o.commands, in.target);
      if (out.target >= 0) {
        const formats::Command& c = o.commands[static_cast<std::size_t>(out.target)];
        for (const formats::Argument& a : in.arguments)
          out.arguments.emplace_back(indexOf(c.parameters, a.name), a.value);
      }
      break;
    }
    case Op::Call:
      out.target = indexOf(o.behaviours, in.target);
      break;
    case Op::Goto:
      out.target = indexOf(o.positions, in.target);
      break;
    case Op::Look:
      out.target = part(in.target);
      out.lookAtPart = out.target >= 0;
      if (!out.lookAtPart) out.target = indexOf(o.positions, in.target);
      break;
    case Op::Gesture:
      out.target = indexOf(o.gestures, in.target);
      break;
    case Op::Attach:
    case Op::Release:
      out.target = in.target.empty() ? -1 : part(in.target);
      break;
    default:
      break;
  }
  return out;
}

Vec3 unit(const Vec3& v, const Vec3& fallback) {
  const double n = v.norm();
  return n > 1e-12 ? Vec3(v / n) : fallback;
}

}  // namespace

std::optional<ObjectModel> compileObject(std::shared_ptr<const formats::SmartObject> object,
                                         const CompileOptions& options, MeshCache& meshes,
                                         formats::Diagnostics& diagnostics) {
  const formats::SmartObject& o = *object;
  formats::ValidateOptions validate;
  validate.postures = options.postures != nullptr ? options.postures : &defaultPostures();
  const formats::Diagnostics problems = formats::validateObject(o, validate);
  diagnostics.append(problems);
  if (problems.hasErrors()) return std::nullopt;

  ObjectModel m;
  m.file = o.source.path;
  m.definition = object;
  m.className = o.description.className;
  m.perceptible = o.description.perceptible;

  // Parents before children: a depth-first walk from the root parts.
  std::vector<int> order;
  std::vector<int> partIndex(o.parts.size(), -1);
  std::function<void(int)> visit = [&](int i) {
    partIndex[static_cast<std::size_t>(i)] = static_cast<int>(order.size());
    order.push_back(i);
    for (std::size_t k = 0; k < o.parts.size(); ++k)
      if (o.parts[k].parent == o.parts[static_cast<std::size_t>(i)].name)
        visit(static_cast<int>(k));
  };
  for (std::size_t i = 0; i < o.parts.size(); ++i)
    if (o.parts[i].parent.empty()) visit(static_cast<int>(i));
  bool geometryOk = true;
  for (int original : order) {
    const formats::Part& p = o.parts[static_cast<std::size_t>(original)];
    PartModel part;
    part.name = p.name;
    part.parent =
        p.parent.empty() ? -1 : partIndex[static_cast<std::size_t>(indexOf(o.parts, p.parent))];
    part.rest = p.transform.isometry();
    part.mass = p.mass;
    part.centerOfMass = p.centerOfMass.value_or(Vec3::Zero());
    part.material = p.material;
    if (p.geometry.kind == formats::Geometry::Kind::Primitive) {
      part.mesh = std::make_shared<Mesh>(tessellate(p.geometry, options.segments));
    } else {
      part.mesh = partMesh(o, static_cast<std::size_t>(original), meshes, diagnostics);
      if (!part.mesh) geometryOk = false;
    }
    if (part.mesh) part.bounds = part.mesh->bounds();
    m.parts.push_back(std::move(part));
  }
  for (std::size_t i = 0; i < m.parts.size(); ++i)
    if (m.parts[i].parent >= 0)
      m.parts[static_cast<std::size_t>(m.parts[i].parent)].children.push_back(static_cast<int>(i));
  if (!geometryOk) return std::nullopt;

  for (const formats::Action& a : o.actions) {
    ActionModel am;
    am.name = a.name;
    am.part = partIndex[static_cast<std::size_t>(indexOf(o.parts, a.part))];
    am.type = a.type;
    am.axis = unit(a.axis, Vec3::UnitZ());
    am.pivot = a.pivot;
    am.min = a.min;
    am.max = a.max;
    am.initial = a.initial;
    am.speed = a.speed;
    m.parts[static_cast<std::size_t>(am.part)].actions.push_back(
        static_cast<int>(m.actions.size()));
    m.actions.push_back(am);
  }
  for (const formats::Command& c : o.commands) {
    CommandModel cm;
    cm.name = c.name;
    cm.parameters = c.parameters;
    for (const formats::CommandMove& mv : c.moves) {
      MoveModel move;
      move.action = indexOf(o.actions, mv.action);
      move.parameter = mv.toParameter.empty() ? -1 : indexOf(c.parameters, mv.toParameter);
      move.to = mv.to.value_or(0.0);
      move.speed = mv.speed.value_or(m.actions[static_cast<std::size_t>(move.action)].speed);
      cm.moves.push_back(move);
    }
    m.commands.push_back(std::move(cm));
  }
  for (const formats::Position& p : o.positions) {
    PositionModel pm;
    pm.name = p.name;
    pm.pose = p.transform.isometry();
    pm.approach = unit(p.approach, Vec3::UnitX());
    pm.capacity = p.capacity;
    pm.part = p.part.empty() ? -1 : partIndex[static_cast<std::size_t>(indexOf(o.parts, p.part))];
    m.positions.push_back(pm);
  }
  const formats::PostureLibrary& postures = *validate.postures;
  for (const formats::Gesture& g : o.gestures) {
    GestureModel gm;
    gm.name = g.name;
    gm.hand = g.hand;
    const std::vector<double>& joints =
        g.posture.name.empty() ? g.posture.joints : postures.find(g.posture.name)->joints;
    for (std::size_t k = 0; k < gm.posture.size() && k < joints.size(); ++k)
      gm.posture[k] = joints[k];
    gm.part = partIndex[static_cast<std::size_t>(indexOf(o.parts, g.part))];
    gm.site = g.site;
    gm.approach = unit(g.approach, -Vec3::UnitZ());
    m.gestures.push_back(gm);
  }
  m.variables = o.variables;
  for (const formats::Behaviour& b : o.behaviours) {
    BehaviourModel bm;
    bm.name = b.name;
    bm.capacity = b.capacity;
    if (b.precondition) {
      bm.precondition = compileCondition(*b.precondition, o);
      bm.preconditionText = formats::printCondition(*b.precondition);
    }
    for (const formats::Instruction& in : b.instructions)
      if (in.op != Op::Comment) bm.instructions.push_back(compileInstruction(in, o, partIndex));
    m.behaviours.push_back(std::move(bm));
  }
  std::vector<double> initial;
  for (const ActionModel& a : m.actions) initial.push_back(a.initial);
  std::vector<Iso3> poses;
  partPoses(m, Iso3::Identity(), initial, std::vector<std::optional<Iso3>>(m.parts.size()), poses);
  for (std::size_t i = 0; i < m.parts.size(); ++i)
    m.restBounds.add(m.parts[i].bounds.transformed(poses[i]));
  return m;
}

void partPoses(const ObjectModel& object, const Iso3& instancePose,
               const std::vector<double>& actionValues,
               const std::vector<std::optional<Iso3>>& placed, std::vector<Iso3>& out) {
  out.resize(object.parts.size());
  for (std::size_t i = 0; i < object.parts.size(); ++i) {
    if (i < placed.size() && placed[i]) {
      out[i] = *placed[i];
      continue;
    }
    const PartModel& p = object.parts[i];
    Iso3 local = p.rest;
    for (int a : p.actions) {
      const ActionModel& action = object.actions[static_cast<std::size_t>(a)];
      const double q = actionValues[static_cast<std::size_t>(a)];
      Iso3 motion = Iso3::Identity();
      if (action.type == formats::ActionType::Rotation) {
        motion.translate(action.pivot);
        motion.rotate(Eigen::AngleAxisd(q, action.axis));
        motion.translate(-action.pivot);
      } else {
        motion.translate(q * action.axis);
      }
      local = motion * local;
    }
    out[i] = (p.parent >= 0 ? out[static_cast<std::size_t>(p.parent)] : instancePose) * local;
  }
}

int ObjectModel::findBehaviour(const std::string& name) const {
  return indexOf(behaviours, name);
}
int ObjectModel::findPart(const std::string& name) const {
  return indexOf(parts, name);
}

}  // namespace somod::runtime
