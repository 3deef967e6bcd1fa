#include "views/mission_editor.h"

#include <QFileInfo>
#include <QLabel>
#include <QTextBlock>
#include <QVBoxLayout>

#include "commands/world_edits.h"
#include "somod/formats/mission.h"
#include "views/behaviour_editor.h"
#include "views/text_marks.h"

namespace somod::modeler {

namespace {

constexpr qint64 kTypingPauseMs = 2000;  ///< a pause this long ends one undo step of typing

}  // namespace

MissionEditor::MissionEditor(WorldDocument* document, QWidget* parent)
    : QWidget(parent),
      document_(document),
      edit_(new BehaviourTextEdit(this)),
      status_(new QLabel(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(edit_);
  layout->addWidget(status_);
  status_->setWordWrap(true);
  edit_->setCompletions([this](const QString& previous, const QString&) {
    QStringList out;
    if (previous == "find")
      out = classes_;
    else if (previous == "use")
      out = behaviours_;
    else if (previous == "goto")
      for (const formats::Place& p : document_->world().places)
        out << QString::fromStdString(p.name);
    else if (previous.isEmpty())
      out = QStringList{"mission", "task", "end", "find", "use", "goto", "wait"};
    else
      out = QStringList{"within", "timeout", "tag", "priority", "on_preempt", "heading"};
    return out;
  });
  parseWhenTypingPauses(edit_, &parseTimer_, &applying_, [this] { parseText(); });
  connect(document, &WorldDocument::currentItemChanged, this, &MissionEditor::showAgent);
  connect(document, &WorldDocument::worldChanged, this, &MissionEditor::showAgent);
  connect(document, &WorldDocument::missionChanged, this, [this](const QString& path) {
    if (path.toStdString() == path_) showAgent();
  });
  showAgent();
}

void MissionEditor::setWorldNames(const QStringList& classes, const QStringList& behaviours) {
  classes_ = classes;
  behaviours_ = behaviours;
}

void MissionEditor::showAgent() {
  if (applying_) return;
  const WorldItem item = document_->currentItem();
  const std::string path =
      item.kind == WorldItem::Kind::Agent ? document_->missionPath(item.index) : std::string();
  const std::string text = document_->missionText(path);
  edit_->setEnabled(!path.empty());
  if (path == path_ && edit_->toPlainText().toStdString() == text) return;
  // Keep text being typed that does not parse yet, as long as it is the same mission.
  if (path == path_ && edit_->hasFocus() &&
      !formats::parseMission(edit_->toPlainText().toStdString()).ok())
    return;
  if (path != path_) ++session_;
  path_ = path;
  applying_ = true;
  edit_->setPlainText(QString::fromStdString(text));
  applying_ = false;
  parseText();
}

void MissionEditor::commitNow() {
  parseTimer_.stop();
  parseText();
}

void MissionEditor::parseText() {
  if (path_.empty()) {
    syntax_ = {};
    tasks_ = 0;
    mark();
    return;
  }
  const std::string text = edit_->toPlainText().toStdString();
  const formats::MissionParse parsed = formats::parseMission(text, path_);
  syntax_ = parsed.diagnostics;
  tasks_ = int(parsed.mission.tasks.size());
  if (parsed.ok() && text != document_->missionText(path_)) {
    if (lastEdit_.isValid() && lastEdit_.elapsed() > kTypingPauseMs) ++session_;
    lastEdit_.start();
    applying_ = true;
    document_->undoStack()->push(new EditMissionCommand(document_, path_, text, session_));
    applying_ = false;
    compiled_ = {};  // about the old text; the next compile says what holds now
  }
  mark();
}

void MissionEditor::setCompileDiagnostics(const formats::Diagnostics& diagnostics) {
  compiled_ = {};
  for (const formats::Diagnostic& d : diagnostics.items())
    if (!path_.empty() && d.file == path_) compiled_.add(d);
  mark();
}

void MissionEditor::mark() {
  QList<QTextEdit::ExtraSelection> marks;
  errors_ = 0;
  QString firstText;
  for (const formats::Diagnostics* list : {&syntax_, &compiled_}) {
    for (const formats::Diagnostic& d : list->items()) {
      if (d.severity == formats::Severity::Error) ++errors_;
      if (firstText.isEmpty())
        firstText = tr("line %1: %2").arg(d.line).arg(QString::fromStdString(d.message));
      if (d.line <= 0 || !edit_->document()->findBlockByNumber(d.line - 1).isValid()) continue;
      marks << diagnosticMark(edit_->document(), d.line, d.column, d.column <= 0, d);
    }
  }
  edit_->setExtraSelections(marks);
  if (path_.empty()) {
    status_->setText(tr("Select an agent to edit its mission."));
  } else if (syntax_.hasErrors()) {
    status_->setText(tr("<span style='color:#b00'>%1</span> — the mission keeps its last text "
                        "that parses")
                         .arg(firstText.toHtmlEscaped()));
  } else if (errors_ > 0) {
    status_->setText(tr("<span style='color:#b00'>%1</span> — the world cannot run")
                         .arg(firstText.toHtmlEscaped()));
  } else {
    status_->setText(tr("%1: %n task(s), no problems", nullptr, tasks_)
                         .arg(QFileInfo(QString::fromStdString(path_)).fileName()));
  }
}

QString MissionEditor::statusText() const {
  return status_->text();
}

}  // namespace somod::modeler
