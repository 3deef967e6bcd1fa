#include "document/item_kind.h"

#include <QStringList>

#include <cmath>

#include "document/item_lists.h"

namespace somod::modeler {

namespace {

struct KindInfo {
  const char* label;
  const char* plural;
  const char* word;
  const char* member;
};

const KindInfo& info(ItemKind kind) {
  static const std::array<KindInfo, 8> table = {{
      {"Description", "Description", "description", "description"},
      {"Part", "Parts", "part", "parts"},
      {"Action", "Actions", "action", "actions"},
      {"Command", "Commands", "command", "commands"},
      {"Position", "Positions", "position", "positions"},
      {"Gesture", "Gestures", "gesture", "gestures"},
      {"Variable", "Variables", "variable", "variables"},
      {"Behaviour", "Behaviours", "behaviour", "behaviours"},
  }};
  return table[static_cast<std::size_t>(kind)];
}

}  // namespace

QString kindLabel(ItemKind kind) {
  return QString::fromLatin1(info(kind).label);
}
QString kindPluralLabel(ItemKind kind) {
  return QString::fromLatin1(info(kind).plural);
}
std::string kindWord(ItemKind kind) {
  return info(kind).word;
}
std::string kindMember(ItemKind kind) {
  return info(kind).member;
}

std::optional<ItemKind> kindOfMember(std::string_view member) {
  for (ItemKind kind : kAllKinds)
    if (member == info(kind).member) return kind;
  return std::nullopt;
}

int itemCount(const formats::SmartObject& object, ItemKind kind) {
  if (kind == ItemKind::Description) return 1;
  return visitList(object, kind, [](const auto& list) { return static_cast<int>(list.size()); });
}

AnyItem itemAt(const formats::SmartObject& object, ItemKind kind, int index) {
  return visitList(object, kind, [index](const auto& list) {
    return AnyItem(list.at(static_cast<std::size_t>(index)));
  });
}

std::string itemName(const formats::SmartObject& object, ItemKind kind, int index) {
  if (kind == ItemKind::Description) return object.description.name;
  return visitList(object, kind, [index](const auto& list) {
    return index >= 0 && index < static_cast<int>(list.size())
               ? list[static_cast<std::size_t>(index)].name
               : std::string();
  });
}

ItemKind kindOf(const AnyItem& item) {
  return static_cast<ItemKind>(item.index() + 1);
}

std::string& nameOf(AnyItem& item) {
  return std::visit([](auto& v) -> std::string& { return v.name; }, item);
}

const std::string& nameOf(const AnyItem& item) {
  return std::visit([](const auto& v) -> const std::string& { return v.name; }, item);
}

int indexOfName(const formats::SmartObject& object, ItemKind kind, std::string_view name) {
  if (kind == ItemKind::Description) return -1;
  return visitList(object, kind, [name](const auto& list) {
    for (std::size_t i = 0; i < list.size(); ++i)
      if (list[i].name == name) return static_cast<int>(i);
    return -1;
  });
}

std::string uniqueName(const formats::SmartObject& object, ItemKind kind, const std::string& base) {
  if (indexOfName(object, kind, base) < 0) return base;
  for (int n = 2;; ++n) {
    std::string candidate = base + "_" + std::to_string(n);
    if (indexOfName(object, kind, candidate) < 0) return candidate;
  }
}

ItemRef itemOfPointer(const std::string& pointer, int* instruction) {
  if (instruction != nullptr) *instruction = -1;
  const QStringList parts =
      QString::fromStdString(pointer).split(QLatin1Char('/'), Qt::SkipEmptyParts);
  if (parts.isEmpty()) return {};
  const std::optional<ItemKind> kind = kindOfMember(parts[0].toStdString());
  if (!kind) return {};
  if (*kind == ItemKind::Description) return ItemRef{ItemKind::Description, 0};
  bool ok = false;
  const int index = parts.size() > 1 ? parts[1].toInt(&ok) : -1;
  if (!ok) return ItemRef{*kind, -1};
  if (instruction != nullptr && parts.size() > 3 && parts[2] == QLatin1String("instructions"))
    *instruction = parts[3].toInt();
  return ItemRef{*kind, index};
}

AnyItem defaultItem(ItemKind kind, const std::string& name) {
  switch (kind) {
    case ItemKind::Part: {
      formats::Part p;
      p.name = name;
      p.mass = 1.0;
      return p;
    }
    case ItemKind::Action: {
      formats::Action a;
      a.name = name;
      a.max = M_PI / 2;
      return a;
    }
    case ItemKind::Command: {
      formats::Command c;
      c.name = name;
      return c;
    }
    case ItemKind::Position: {
      formats::Position p;
      p.name = name;
      p.transform.translation = formats::Vec3(1.0, 0.0, 0.0);
      p.transform.rpy = formats::Vec3(0.0, 0.0, M_PI);
      p.approach = -formats::Vec3::UnitX();
      return p;
    }
    case ItemKind::Gesture: {
      formats::Gesture g;
      g.name = name;
      g.posture.name = "power_sphere";
      return g;
    }
    case ItemKind::Variable: {
      formats::Variable v;
      v.name = name;
      return v;
    }
    case ItemKind::Behaviour:
    case ItemKind::Description: {
      formats::Behaviour b;
      b.name = name;
      return b;
    }
  }
  return formats::Behaviour{};
}

}  // namespace somod::modeler
