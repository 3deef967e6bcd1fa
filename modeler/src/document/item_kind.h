// The eight interaction feature classes as item kinds, and a value that holds one item of
// any kind, so that generic commands and models can treat every class alike.
#pragma once

#include <QString>

#include <array>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>

#include "somod/formats/object.h"

namespace somod::modeler {

/// The feature classes of the paper's Table 1, in file order.
enum class ItemKind { Description, Part, Action, Command, Position, Gesture, Variable, Behaviour };

/// Every kind, in file order.
inline constexpr std::array<ItemKind, 8> kAllKinds = {
    ItemKind::Description, ItemKind::Part,    ItemKind::Action,   ItemKind::Command,
    ItemKind::Position,    ItemKind::Gesture, ItemKind::Variable, ItemKind::Behaviour};

/// One item of a list kind (every kind but Description).
using AnyItem = std::variant<formats::Part, formats::Action, formats::Command, formats::Position,
                             formats::Gesture, formats::Variable, formats::Behaviour>;

/// The kind of the item type T (one of AnyItem's alternatives).
template <class T>
constexpr ItemKind kindFor() {
  if constexpr (std::is_same_v<T, formats::Part>) return ItemKind::Part;
  if constexpr (std::is_same_v<T, formats::Action>) return ItemKind::Action;
  if constexpr (std::is_same_v<T, formats::Command>) return ItemKind::Command;
  if constexpr (std::is_same_v<T, formats::Position>) return ItemKind::Position;
  if constexpr (std::is_same_v<T, formats::Gesture>) return ItemKind::Gesture;
  if constexpr (std::is_same_v<T, formats::Variable>) return ItemKind::Variable;
  if constexpr (std::is_same_v<T, formats::Behaviour>) return ItemKind::Behaviour;
  return ItemKind::Description;
}

/// A reference to one item: a kind and an index in its list (0 for the description).
struct ItemRef {
  ItemKind kind = ItemKind::Description;
  int index = -1;  ///< -1: the group of the kind itself, or nothing
  /// True when it names an item (or the description).
  bool valid() const { return index >= 0; }
  bool operator==(const ItemRef& o) const { return kind == o.kind && index == o.index; }
  bool operator!=(const ItemRef& o) const { return !(*this == o); }
};

/// "Part", "Action", ... for menus and messages.
QString kindLabel(ItemKind kind);
/// "Parts", "Actions", ... for the tree groups.
QString kindPluralLabel(ItemKind kind);
/// "part", "action", ... for messages and default names.
std::string kindWord(ItemKind kind);
/// The JSON member of the kind: "parts", "actions", ...; "description" for Description.
std::string kindMember(ItemKind kind);
/// The kind of a JSON member name, if it is one.
std::optional<ItemKind> kindOfMember(std::string_view member);

/// Number of items of a kind in the object (1 for Description).
int itemCount(const formats::SmartObject& object, ItemKind kind);
/// The item at index (kind must not be Description).
AnyItem itemAt(const formats::SmartObject& object, ItemKind kind, int index);
/// The name of an item ("" for the description).
std::string itemName(const formats::SmartObject& object, ItemKind kind, int index);
/// The kind of an item value.
ItemKind kindOf(const AnyItem& item);
/// The name field of an item value.
std::string& nameOf(AnyItem& item);
/// The name field of an item value.
const std::string& nameOf(const AnyItem& item);
/// Index of the item of that kind and name, or -1.
int indexOfName(const formats::SmartObject& object, ItemKind kind, std::string_view name);
/// A name not yet used by an item of that kind: base, base_2, base_3, ...
std::string uniqueName(const formats::SmartObject& object, ItemKind kind, const std::string& base);
/// The item a JSON pointer points into ("/parts/2/geometry" is part 2); instruction (if
/// given) receives the index after "/instructions/" of a behaviour pointer, else -1.
ItemRef itemOfPointer(const std::string& pointer, int* instruction = nullptr);

/// A new item of the kind with sensible defaults and the given name.
AnyItem defaultItem(ItemKind kind, const std::string& name);

}  // namespace somod::modeler
