// Importing geometry: read a mesh file with the runtime's assimp import, choose which of
// its nodes become parts.
#pragma once

#include <QDialog>

#include "somod/runtime/geometry.h"

class QTreeWidget;
class QLabel;

namespace somod::modeler {

/// Lists the nodes of a mesh file with check boxes.
class ImportDialog : public QDialog {
  Q_OBJECT
 public:
  /// file must have loaded.
  ImportDialog(std::shared_ptr<const runtime::MeshFile> file, QWidget* parent = nullptr);
  /// The checked node names; empty string for the whole file as one part.
  QStringList chosenNodes() const;
  /// Checks exactly the named nodes (for tests and scripting).
  void setChosen(const QStringList& nodes);

 private:
  std::shared_ptr<const runtime::MeshFile> file_;
  QTreeWidget* list_;
};

}  // namespace somod::modeler
