// Seeded random edits through the editor's own commands, for the property and crash-recovery
// tests: the same seed and starting object give the same sequence of edits in any process.
#pragma once

#include <QString>

#include <cstdint>

#include "document/object_document.h"

namespace somod::modeler {

/// A small deterministic generator (SplitMix64): the same numbers on every platform.
class EditRandom {
 public:
  explicit EditRandom(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  /// A whole number in [0, n) (0 when n <= 0).
  int below(int n);
  /// A real number in [lo, hi).
  double between(double lo, double hi);

 private:
  std::uint64_t state_;
};

/// Makes one random edit of the document through undoable commands (add, duplicate,
/// remove with its references, rename, or change a field of an item or the description)
/// and returns what it did, e.g. "rename part leaf -> e17". An edit the editor refuses
/// leaves the document as it was and says so.
QString randomEdit(ObjectDocument* document, EditRandom& random);

}  // namespace somod::modeler
