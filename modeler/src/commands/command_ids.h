// Ids of undo commands that merge with their successors (QUndoCommand::id).
#pragma once

namespace somod::modeler {

/// Merge ids; commands with other ids never merge.
enum CommandId {
  kChangeItemId = 1,
  kChangeDescriptionId = 2,
  kEditBehavioursId = 3,
  kChangeWorldId = 4,
  kEditMissionId = 5
};

}  // namespace somod::modeler
