// Renaming an item with every reference to it (behaviours, command moves, gestures,
// positions, actions and part parents follow).
#pragma once

#include <QString>

#include "document/object_document.h"

namespace somod::modeler {

/// Why a name cannot be used, or empty when it can.
QString renameProblem(const formats::SmartObject& object, ItemRef ref, const std::string& name);

/// Renames the item and its references as one undo step; false (and problem set) when the
/// name is not an identifier or already used by another item of the kind.
bool renameItem(ObjectDocument* document, ItemRef ref, const std::string& name,
                QString* problem = nullptr);

}  // namespace somod::modeler
