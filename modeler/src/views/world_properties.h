// The properties of the selected instance or agent as fields: an instance's name, object
// file, position (m) and roll/pitch/yaw (degrees) and its initial variable overrides; an
// agent's name, body preset, start (m, degrees), perception settings and mission file.
// Every change is an undo step (consecutive changes of one field merge).
#pragma once

#include <QWidget>

#include "document/world_document.h"

class QFormLayout;
class QTableWidget;

namespace somod::modeler {

/// The property panel of a world.
class WorldProperties : public QWidget {
  Q_OBJECT
 public:
  explicit WorldProperties(WorldDocument* document, QWidget* parent = nullptr);
  /// The form is built again for the current item (after a change from elsewhere).
  void rebuild();
  /// The overrides table of an instance (null when an agent or nothing is selected).
  QTableWidget* variablesTable() const { return variables_; }

 private:
  void buildInstance(int index);
  void buildAgent(int index);
  void overrideEdited(int index, int row, const QString& text);

  WorldDocument* document_;
  QWidget* form_ = nullptr;
  QTableWidget* variables_ = nullptr;
  bool applying_ = false;
};

/// Parses text as a value of variable v ("" is no override: nullopt and ok); false in ok
/// with a reason when it cannot be one.
std::optional<formats::Value> parseVariableValue(const formats::Variable& v, const QString& text,
                                                 bool* ok, QString* why);

}  // namespace somod::modeler
