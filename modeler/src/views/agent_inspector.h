// What the selected agent is doing, from the frame shown (live or replayed): its mission,
// task and step, the behaviour and instruction it runs, what it perceives (class, whole or
// part, confidence, position, distance), the claim it holds and the claims refused with
// their reasons; and every object's variables (bold where they differ from the initial
// value) with who uses which behaviour; and, in a live run, the agent's two retinas.
#pragma once

#include <QWidget>

#include <memory>

#include "document/world_document.h"
#include "preview/run_frame.h"

class QLabel;
class QTableWidget;
class QTreeWidget;

namespace somod::modeler {

class PictureView;

/// The agent and object panel of a run.
class AgentInspector : public QWidget {
  Q_OBJECT
 public:
  explicit AgentInspector(WorldDocument* document, QWidget* parent = nullptr);
  /// Shows a frame (null: nothing).
  void setFrame(std::shared_ptr<const RunFrame> frame);
  /// The summary of the selected agent ("ana: running task cone, step 2 …").
  QString agentText() const;
  /// The percepts table and the objects' variables tree.
  QTableWidget* perceptsTable() const { return percepts_; }
  /// The selected agent's two retinas (Figures 4 and 6 style); empty when the frame has none.
  PictureView* retinas() const { return retinas_; }
  QTreeWidget* objectsTree() const { return objects_; }

 private:
  void refresh();

  WorldDocument* document_;
  std::shared_ptr<const RunFrame> frame_;
  QLabel* agent_;
  QLabel* claims_;
  PictureView* retinas_;
  QLabel* retinasNote_;
  QTableWidget* percepts_;
  QTreeWidget* objects_;
};

/// A one-paragraph description of agent's state in a frame: mission, task, step, behaviour
/// and instruction.
QString describeAgent(const RunFrame& frame, int agent);
/// The claims agent holds and those refused so far.
QString describeClaims(const RunFrame& frame, int agent);

}  // namespace somod::modeler
