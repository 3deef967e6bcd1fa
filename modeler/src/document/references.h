// The references between items of a smart object (a gesture names its part, a behaviour
// walks to a position, ...): finding them, following a rename, and removing those that a
// deletion would leave dangling.
#pragma once

#include <string>
#include <vector>

#include "document/item_kind.h"

namespace somod::modeler {

/// One place that names an item.
struct Reference {
  ItemRef owner;      ///< the item holding the reference
  std::string where;  ///< for people: "behaviour 'open': goto front"
};

/// Every reference to the item of kind and name.
std::vector<Reference> findReferences(const formats::SmartObject& object, ItemKind kind,
                                      const std::string& name);

/// Renames the item of kind from oldName to newName and every reference to it.
void renameItemEverywhere(formats::SmartObject& object, ItemKind kind, const std::string& oldName,
                          const std::string& newName);

/// Removes the item of kind and name and makes every reference to it go away: child parts
/// move to the removed part's parent, positions leave it, actions and gestures on it are
/// removed with it (and, in turn, what refers to them), command moves of a removed action,
/// instructions naming a removed item and precondition terms on a removed variable go.
void removeItemAndReferences(formats::SmartObject& object, ItemKind kind, const std::string& name);

}  // namespace somod::modeler
