#include "commands/random_edits.h"

#include <cmath>
#include <string>

#include "commands/add_remove_item.h"
#include "commands/change_value.h"
#include "commands/rename_item.h"

namespace somod::modeler {

std::uint64_t EditRandom::next() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

int EditRandom::below(int n) {
  return n <= 0 ? 0 : static_cast<int>(next() % static_cast<std::uint64_t>(n));
}

double EditRandom::between(double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53;
}

namespace {

/// A list kind chosen at random (every kind but the description).
ItemKind listKind(EditRandom& random) {
  return kAllKinds[static_cast<std::size_t>(1 + random.below(7))];
}

/// A value rounded to a millimetre (or a milliradian), as a user would type it.
double typed(double v) {
  return std::round(v * 1000.0) / 1000.0;
}

QString describe(const char* what, ItemKind kind, const std::string& name) {
  return QStringLiteral("%1 %2 %3")
      .arg(what, QString::fromStdString(kindWord(kind)), QString::fromStdString(name));
}

QString changeField(ObjectDocument* document, EditRandom& random) {
  const formats::SmartObject& o = document->object();
  switch (random.below(6)) {
    case 0: {
      formats::Description d = o.description;
      d.name = "edited " + std::to_string(random.below(1000));
      changeDescription(document, d, "name");
      return QStringLiteral("description name");
    }
    case 1: {
      formats::Description d = o.description;
      d.text += " more";
      changeDescription(document, d, "text");
      return QStringLiteral("description text");
    }
    case 2:
      if (o.parts.empty()) break;
      {
        const int i = random.below(static_cast<int>(o.parts.size()));
        const int axis = random.below(3);
        const double by = typed(random.between(-0.2, 0.2));
        edit<formats::Part>(document, i, QStringLiteral("translation#%1").arg(axis),
                            [&](formats::Part& p) { p.transform.translation[axis] += by; });
        return describe("move", ItemKind::Part, o.parts[static_cast<std::size_t>(i)].name);
      }
    case 3:
      if (o.parts.empty()) break;
      {
        const int i = random.below(static_cast<int>(o.parts.size()));
        const double mass = typed(random.between(0.0, 20.0));  // kilograms
        edit<formats::Part>(document, i, "mass", [&](formats::Part& p) { p.mass = mass; });
        return describe("weigh", ItemKind::Part, o.parts[static_cast<std::size_t>(i)].name);
      }
    case 4:
      if (o.positions.empty()) break;
      {
        const int i = random.below(static_cast<int>(o.positions.size()));
        const int capacity = 1 + random.below(4);
        edit<formats::Position>(document, i, "capacity",
                                [&](formats::Position& p) { p.capacity = capacity; });
        return describe("capacity of", ItemKind::Position,
                        o.positions[static_cast<std::size_t>(i)].name);
      }
    default:
      if (o.variables.empty()) break;
      {
        const int i = random.below(static_cast<int>(o.variables.size()));
        formats::Variable v = o.variables[static_cast<std::size_t>(i)];
        edit<formats::Variable>(document, i, "description", [&](formats::Variable& x) {
          x.description = "changed " + std::to_string(random.below(100));
        });
        return describe("describe", ItemKind::Variable, v.name);
      }
  }
  return QStringLiteral("no field to change");
}

}  // namespace

QString randomEdit(ObjectDocument* document, EditRandom& random) {
  const formats::SmartObject& o = document->object();
  const ItemKind kind = listKind(random);
  const int count = itemCount(o, kind);
  switch (random.below(5)) {
    case 0: {
      const int i = addNewItem(document, kind);
      return describe("add", kind, itemName(document->object(), kind, i));
    }
    case 1: {
      if (count == 0) break;
      const ItemRef ref{kind, random.below(count)};
      const int i = duplicateItem(document, ref);
      return describe("duplicate", kind, itemName(document->object(), kind, i));
    }
    case 2: {
      if (count == 0) break;
      const ItemRef ref{kind, random.below(count)};
      const std::string name = itemName(o, kind, ref.index);
      if (!removeItem(document, ref, RemovePolicy::Fix)) return describe("kept", kind, name);
      return describe("remove", kind, name);
    }
    case 3: {
      if (count == 0) break;
      const ItemRef ref{kind, random.below(count)};
      const std::string before = itemName(o, kind, ref.index);
      const std::string name = uniqueName(o, kind, "e" + std::to_string(random.below(100)));
      if (!renameItem(document, ref, name)) return describe("kept the name of", kind, before);
      return describe("rename", kind, before) + " -> " + QString::fromStdString(name);
    }
    default:
      break;
  }
  return changeField(document, random);
}

}  // namespace somod::modeler
