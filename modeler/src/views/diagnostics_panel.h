// The diagnostics panel: what the format validator says about the object, live (debounced
// after each change), plus what the reader said when the file was opened and what mesh
// import said. Activating a row selects the item it is about, or the behaviour line.
#pragma once

#include <QTimer>
#include <QTreeWidget>

#include "document/object_document.h"
#include "somod/formats/postures.h"

namespace somod::modeler {

/// A list of diagnostics over a document.
class DiagnosticsPanel : public QTreeWidget {
  Q_OBJECT
 public:
  /// Validates document (named postures checked against postures, which may be null).
  DiagnosticsPanel(ObjectDocument* document, const formats::PostureLibrary* postures,
                   QWidget* parent = nullptr);
  /// What the reader said when the file was opened; shown until the document is saved.
  void setReadDiagnostics(const formats::Diagnostics& read);
  /// What mesh import says about the parts as they are now.
  void setMeshDiagnostics(const formats::Diagnostics& mesh);
  /// Validates now instead of after the pause.
  void validateNow();
  /// What is on show.
  const std::vector<formats::Diagnostic>& shown() const { return shown_; }

 signals:
  /// A diagnostic was activated (double click or Enter).
  void diagnosticActivated(const formats::Diagnostic& diagnostic);
  /// The error and warning counts changed.
  void countsChanged(int errors, int warnings);

 private:
  ObjectDocument* document_;
  const formats::PostureLibrary* postures_;
  formats::Diagnostics read_;
  formats::Diagnostics mesh_;
  std::vector<formats::Diagnostic> shown_;
  QTimer timer_;
};

}  // namespace somod::modeler
