// Parts from an imported mesh file, and keeping mesh paths right when the object file moves.
#pragma once

#include <QStringList>

#include "document/object_document.h"

namespace somod::modeler {

/// Adds one part per node of meshPath (an empty node: the whole file) as one undo step;
/// the part names are the node names made identifiers and unique. The mesh path is stored
/// relative to the object file, or absolute while the document is untitled. Returns the
/// number of parts added.
int importMeshParts(ObjectDocument* document, const QString& meshPath, const QStringList& nodes);

/// Rewrites relative mesh paths so they still reach the same files from newDirectory (and
/// makes absolute ones relative), as one undo step; returns how many parts changed.
int rebaseMeshPaths(ObjectDocument* document, const QString& newDirectory);

/// A valid item name made from any text ("Door Leaf.001" -> "Door_Leaf_001").
std::string identifierFrom(const QString& text);

}  // namespace somod::modeler
