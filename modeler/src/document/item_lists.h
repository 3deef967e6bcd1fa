// Access to the item list of a kind inside a SmartObject, for generic code (internal).
#pragma once

#include <stdexcept>
#include <utility>

#include "document/item_kind.h"

namespace somod::modeler {

/// Calls f with the vector holding items of kind (kind must not be Description).
template <class Object, class F>
decltype(auto) visitList(Object& object, ItemKind kind, F&& f) {
  switch (kind) {
    case ItemKind::Part:
      return f(object.parts);
    case ItemKind::Action:
      return f(object.actions);
    case ItemKind::Command:
      return f(object.commands);
    case ItemKind::Position:
      return f(object.positions);
    case ItemKind::Gesture:
      return f(object.gestures);
    case ItemKind::Variable:
      return f(object.variables);
    case ItemKind::Behaviour:
      return f(object.behaviours);
    case ItemKind::Description:
      break;
  }
  throw std::logic_error("the description is not a list");
}

}  // namespace somod::modeler
