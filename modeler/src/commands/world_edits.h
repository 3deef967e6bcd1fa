// Edits of a world: one command replaces the whole definition with an edited copy (a world
// is small: a few dozen instances and agents), so every edit — a moved instance, an
// override, an added agent — undoes exactly. Consecutive edits of one field merge, as
// ChangeValueCommand does for objects. Mission texts have their own command.
#pragma once

#include <QUndoCommand>

#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "document/world_document.h"

namespace somod::modeler {

/// Replaces the world definition (and, optionally, sets one mission text with it).
class ChangeWorldCommand : public QUndoCommand {
 public:
  /// field: a merge key ("instance 2 translation"); empty never merges.
  ChangeWorldCommand(WorldDocument* document, formats::WorldSpec after, QString field,
                     const QString& text, QUndoCommand* parent = nullptr);
  /// Also sets the text of the mission file at path (an added agent's new mission).
  void setMission(const std::string& path, const std::string& text);
  void redo() override;
  void undo() override;
  int id() const override;
  bool mergeWith(const QUndoCommand* other) override;

 private:
  WorldDocument* document_;
  formats::WorldSpec before_;
  formats::WorldSpec after_;
  QString field_;
  std::string missionPath_;
  std::optional<std::string> missionBefore_;
  std::string missionAfter_;
};

/// Replaces the text of a mission file; edits of one typing session merge.
class EditMissionCommand : public QUndoCommand {
 public:
  EditMissionCommand(WorldDocument* document, std::string path, std::string text, int session,
                     QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;
  int id() const override;
  bool mergeWith(const QUndoCommand* other) override;

 private:
  WorldDocument* document_;
  std::string path_;
  std::string before_;
  std::string after_;
  int session_;
};

/// Pushes an edit of one field of the instance (T = formats::ObjectInstance) or agent
/// (formats::AgentSpec) at index: change(T&). Does nothing when the value is unchanged.
template <class T, class F>
void editWorldItem(WorldDocument* document, int index, const QString& field, F&& change) {
  formats::WorldSpec w = document->world();
  constexpr bool instance = std::is_same_v<T, formats::ObjectInstance>;
  std::vector<T>& list = [&]() -> std::vector<T>& {
    if constexpr (instance)
      return w.objects;
    else
      return w.agents;
  }();
  change(list.at(std::size_t(index)));
  if (w == document->world()) return;
  const QString name = QString::fromStdString(list[std::size_t(index)].name);
  const QString key =
      QStringLiteral("%1 %2 %3").arg(instance ? "instance" : "agent").arg(index).arg(field);
  document->undoStack()->push(new ChangeWorldCommand(
      document, std::move(w), key, QObject::tr("Change %1 of %2").arg(field, name)));
}

/// Pushes an edit of one field of instance index: change(formats::ObjectInstance&).
template <class F>
void editInstance(WorldDocument* document, int index, const QString& field, F&& change) {
  editWorldItem<formats::ObjectInstance>(document, index, field, std::forward<F>(change));
}

/// Pushes an edit of one field of agent index: change(formats::AgentSpec&).
template <class F>
void editAgent(WorldDocument* document, int index, const QString& field, F&& change) {
  editWorldItem<formats::AgentSpec>(document, index, field, std::forward<F>(change));
}

/// One gizmo drag of an instance or agent: update() as the mouse moves; the whole drag is
/// one undo step ("Move door", "Turn ana").
class WorldDrag {
 public:
  /// rotation: the drag turns the item (else it moves it).
  WorldDrag(WorldDocument* document, WorldItem item, bool rotation);
  /// The item.
  WorldItem item() const { return item_; }
  /// The world as it was when the drag started.
  const formats::WorldSpec& start() const { return start_; }
  /// Sets the world to the dragged one as part of this drag.
  void update(formats::WorldSpec world);

 private:
  WorldDocument* document_;
  WorldItem item_;
  formats::WorldSpec start_;
  QString field_;
  QString text_;
};

/// Places another instance of an object file (path relative to the world, or absolute)
/// at a point; selects it. Returns its index.
int addInstance(WorldDocument* document, const std::string& file, const Eigen::Vector3d& at);
/// Adds an agent at a point with a body preset, default perception and a new mission file
/// next to the world (NAME.mission, a task that waits); selects it. Returns its index.
int addAgent(WorldDocument* document, const std::string& preset, const Eigen::Vector3d& at);
/// Removes the instance or agent; false when item is not valid.
bool removeWorldItem(WorldDocument* document, WorldItem item);
/// A name not used by any instance or agent of the world: stem, stem_2, stem_3, …
std::string unusedWorldName(const formats::WorldSpec& world, const std::string& stem);

}  // namespace somod::modeler
