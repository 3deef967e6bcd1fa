#include "document/references.h"

#include <algorithm>

#include "document/item_lists.h"
#include "somod/formats/behaviour_text.h"

namespace somod::modeler {

namespace {

using formats::Condition;
using formats::Instruction;
using formats::Op;

/// Calls f(kind, nameField, owner, where) for every name reference in the object.
template <class F>
void forEachReference(formats::SmartObject& object, F&& f) {
  for (std::size_t i = 0; i < object.parts.size(); ++i) {
    formats::Part& p = object.parts[i];
    if (!p.parent.empty())
      f(ItemKind::Part, p.parent, ItemRef{ItemKind::Part, int(i)}, "part '" + p.name + "' parent");
  }
  for (std::size_t i = 0; i < object.actions.size(); ++i) {
    formats::Action& a = object.actions[i];
    f(ItemKind::Part, a.part, ItemRef{ItemKind::Action, int(i)}, "action '" + a.name + "' part");
  }
  for (std::size_t i = 0; i < object.commands.size(); ++i) {
    formats::Command& c = object.commands[i];
    for (formats::CommandMove& m : c.moves)
      f(ItemKind::Action, m.action, ItemRef{ItemKind::Command, int(i)},
        "command '" + c.name + "' move");
  }
  for (std::size_t i = 0; i < object.positions.size(); ++i) {
    formats::Position& p = object.positions[i];
    if (!p.part.empty())
      f(ItemKind::Part, p.part, ItemRef{ItemKind::Position, int(i)},
        "position '" + p.name + "' part");
  }
  for (std::size_t i = 0; i < object.gestures.size(); ++i) {
    formats::Gesture& g = object.gestures[i];
    f(ItemKind::Part, g.part, ItemRef{ItemKind::Gesture, int(i)}, "gesture '" + g.name + "' part");
  }
  for (std::size_t i = 0; i < object.behaviours.size(); ++i) {
    formats::Behaviour& b = object.behaviours[i];
    const ItemRef owner{ItemKind::Behaviour, int(i)};
    const std::string prefix = "behaviour '" + b.name + "': ";
    auto conditionRefs = [&](Condition& c, const std::string& where, auto& self) -> void {
      if (c.kind == Condition::Kind::Compare) f(ItemKind::Variable, c.variable, owner, where);
      for (Condition& operand : c.operands) self(operand, where, self);
    };
    if (b.precondition) conditionRefs(*b.precondition, prefix + "precondition", conditionRefs);
    for (Instruction& in : b.instructions) {
      const std::string where = prefix + formats::printInstruction(in);
      switch (in.op) {
        case Op::Set:
          f(ItemKind::Variable, in.target, owner, where);
          break;
        case Op::Play:
          f(ItemKind::Command, in.target, owner, where);
          break;
        case Op::Call:
          f(ItemKind::Behaviour, in.target, owner, where);
          break;
        case Op::Goto:
          f(ItemKind::Position, in.target, owner, where);
          break;
        case Op::Gesture:
          f(ItemKind::Gesture, in.target, owner, where);
          break;
        case Op::Look:
          f(ItemKind::Part, in.target, owner, where);
          f(ItemKind::Position, in.target, owner, where);
          break;
        case Op::Attach:
        case Op::Release:
          if (!in.target.empty()) f(ItemKind::Part, in.target, owner, where);
          break;
        case Op::Check:
        case Op::WaitUntil:
          if (in.condition) conditionRefs(*in.condition, where, conditionRefs);
          break;
        default:
          break;
      }
    }
  }
}

bool conditionUses(const Condition& c, const std::string& variable) {
  if (c.kind == Condition::Kind::Compare) return c.variable == variable;
  return std::any_of(c.operands.begin(), c.operands.end(),
                     [&](const Condition& o) { return conditionUses(o, variable); });
}

/// The condition without the terms on variable; nullopt when nothing is left.
std::optional<Condition> pruneCondition(const Condition& c, const std::string& variable) {
  if (c.kind == Condition::Kind::Compare)
    return c.variable == variable ? std::nullopt : std::optional<Condition>(c);
  if (c.kind == Condition::Kind::Not) {
    if (c.operands.empty()) return std::nullopt;
    std::optional<Condition> inner = pruneCondition(c.operands.front(), variable);
    if (!inner) return std::nullopt;
    Condition out = c;
    out.operands = {*inner};
    return out;
  }
  Condition out = c;
  out.operands.clear();
  for (const Condition& o : c.operands)
    if (std::optional<Condition> kept = pruneCondition(o, variable)) out.operands.push_back(*kept);
  if (out.operands.empty()) return std::nullopt;
  if (out.operands.size() == 1) return out.operands.front();
  return out;
}

/// True when the instruction cannot stay once the item of kind and name is gone.
bool instructionNeeds(const Instruction& in, ItemKind kind, const std::string& name) {
  switch (kind) {
    case ItemKind::Variable:
      if (in.op == Op::Set) return in.target == name;
      if (in.op == Op::Check || in.op == Op::WaitUntil)
        return in.condition && conditionUses(*in.condition, name);
      return false;
    case ItemKind::Command:
      return in.op == Op::Play && in.target == name;
    case ItemKind::Behaviour:
      return in.op == Op::Call && in.target == name;
    case ItemKind::Position:
      return (in.op == Op::Goto || in.op == Op::Look) && in.target == name;
    case ItemKind::Gesture:
      return in.op == Op::Gesture && in.target == name;
    case ItemKind::Part:
      return (in.op == Op::Look || in.op == Op::Attach) && in.target == name;
    default:
      return false;
  }
}

}  // namespace

std::vector<Reference> findReferences(const formats::SmartObject& object, ItemKind kind,
                                      const std::string& name) {
  std::vector<Reference> out;
  formats::SmartObject copy = object;
  forEachReference(copy, [&](ItemKind k, std::string& field, ItemRef owner, std::string where) {
    if (k == kind && field == name &&
        !(owner.kind == kind && itemName(copy, kind, owner.index) == name))
      out.push_back(Reference{owner, std::move(where)});
  });
  return out;
}

void renameItemEverywhere(formats::SmartObject& object, ItemKind kind, const std::string& oldName,
                          const std::string& newName) {
  if (kind == ItemKind::Description) {
    object.description.name = newName;
    return;
  }
  const int index = indexOfName(object, kind, oldName);
  if (index < 0) return;
  forEachReference(object, [&](ItemKind k, std::string& field, ItemRef, const std::string&) {
    if (k == kind && field == oldName) field = newName;
  });
  visitList(object, kind, [&](auto& list) { list[std::size_t(index)].name = newName; });
}

void removeItemAndReferences(formats::SmartObject& object, ItemKind kind, const std::string& name) {
  const int index = indexOfName(object, kind, name);
  if (index < 0) return;
  std::vector<std::pair<ItemKind, std::string>> cascade;
  if (kind == ItemKind::Part) {
    const std::string parent = object.parts[std::size_t(index)].parent;
    for (formats::Part& p : object.parts)
      if (p.parent == name) p.parent = parent;
    for (formats::Position& p : object.positions)
      if (p.part == name) p.part.clear();
    for (const formats::Action& a : object.actions)
      if (a.part == name) cascade.emplace_back(ItemKind::Action, a.name);
    for (const formats::Gesture& g : object.gestures)
      if (g.part == name) cascade.emplace_back(ItemKind::Gesture, g.name);
  }
  if (kind == ItemKind::Action) {
    for (formats::Command& c : object.commands)
      c.moves.erase(std::remove_if(c.moves.begin(), c.moves.end(),
                                   [&](const formats::CommandMove& m) { return m.action == name; }),
                    c.moves.end());
  }
  for (formats::Behaviour& b : object.behaviours) {
    if (kind == ItemKind::Variable && b.precondition)
      b.precondition = pruneCondition(*b.precondition, name);
    auto& list = b.instructions;
    list.erase(
        std::remove_if(list.begin(), list.end(),
                       [&](const Instruction& in) { return instructionNeeds(in, kind, name); }),
        list.end());
    if (kind == ItemKind::Part)
      for (Instruction& in : list)
        if (in.op == Op::Release && in.target == name) in.target.clear();
  }
  visitList(object, kind, [&](auto& list) { list.erase(list.begin() + index); });
  for (const auto& [k, n] : cascade) removeItemAndReferences(object, k, n);
}

}  // namespace somod::modeler
