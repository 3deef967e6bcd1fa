// The document of one world (*.world.json): the definition, the texts of the missions its
// agents name, its file, its dirty state and its undo stack. Like ObjectDocument, it
// changes only through the methods here (called by undo commands), each emitting a signal.
#pragma once

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <map>
#include <memory>
#include <string>

#include "somod/formats/diagnostics.h"
#include "somod/formats/world.h"

namespace somod::modeler {

/// What is selected in a world: an object instance, an agent, or nothing.
struct WorldItem {
  enum class Kind { None, Instance, Agent };
  Kind kind = Kind::None;
  int index = -1;
  bool valid() const { return kind != Kind::None && index >= 0; }
  bool operator==(const WorldItem& o) const { return kind == o.kind && index == o.index; }
  bool operator!=(const WorldItem& o) const { return !(*this == o); }
};

/// One open world.
class WorldDocument : public QObject {
  Q_OBJECT
 public:
  /// Mission texts by the absolute path of their file.
  using MissionTexts = std::map<std::string, std::string>;

  /// An empty, untitled world (its files are resolved against the current folder).
  explicit WorldDocument(QObject* parent = nullptr);

  /// Reads a world file and the missions its agents name; null and diagnostics when the
  /// file is not a world at all. A mission file that cannot be read opens as an empty text
  /// (the diagnostics say so) and is written when the world is saved.
  static std::unique_ptr<WorldDocument> load(const QString& path,
                                             formats::Diagnostics& diagnostics);

  /// The definition as it is now.
  const formats::WorldSpec& world() const { return world_; }
  /// Every mission text the agents name.
  const MissionTexts& missions() const { return missions_; }
  /// The absolute path of agent's mission file; empty when it names none.
  std::string missionPath(int agent) const;
  /// The text of a mission file (empty when unknown).
  std::string missionText(const std::string& path) const;
  /// The file; empty when untitled.
  const QString& filePath() const { return filePath_; }
  /// The folder relative paths are resolved against.
  QString baseDirectory() const;
  /// "grasp.world.json", or "untitled.world.json".
  QString displayName() const;
  /// True when there are changes since the last save (or load).
  bool isModified() const { return !undoStack_.isClean(); }
  /// The undo stack every edit goes through.
  QUndoStack* undoStack() { return &undoStack_; }

  /// Saves the world and every mission text that differs from its file, each atomically
  /// (a temporary file, then a rename). Saving into another folder rewrites the relative
  /// object and mission paths so that they still reach the same files.
  formats::Diagnostics save(const QString& path);

  // --- modifications; called by undo commands only ---

  /// Replaces the whole definition (and adds missions new agents name, as empty texts).
  void setWorld(const formats::WorldSpec& world);
  /// Replaces the text of one mission file.
  void setMissionText(const std::string& path, const std::string& text);

  // --- selection (not undoable) ---

  /// The selected item.
  WorldItem currentItem() const { return current_; }
  /// Selects an item (an index out of range selects nothing).
  void setCurrentItem(WorldItem item);

 signals:
  /// The definition changed; structural says the number of instances or agents did.
  void worldChanged(bool structural);
  /// A mission text changed.
  void missionChanged(const QString& path);
  /// Any change (after the specific signal), for debounced consumers.
  void changed();
  /// The selection changed.
  void currentItemChanged(WorldItem item);
  /// The file path changed (save as).
  void filePathChanged(const QString& path);
  /// The modified state changed.
  void modifiedChanged(bool modified);

 private:
  std::string absolute(const std::string& relative) const;
  /// Reads a mission file the document does not hold yet (problems as warnings).
  void readMission(const std::string& file, formats::Diagnostics* diagnostics);
  void fixCurrent();

  formats::WorldSpec world_;
  MissionTexts missions_;
  MissionTexts saved_;  ///< what the mission files held when read or last written
  QString filePath_;
  QUndoStack undoStack_;
  WorldItem current_;
};

/// Whether path names a world file (*.world.json) rather than an object.
bool isWorldFile(const QString& path);

/// Number of items of a kind in a world.
int worldItemCount(const formats::WorldSpec& world, WorldItem::Kind kind);

}  // namespace somod::modeler
