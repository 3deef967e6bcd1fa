#include "views/agent_inspector.h"

#include <QHeaderView>
#include <QLabel>
#include <QSplitter>
#include <QTableWidget>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

#include "preview/look_picture.h"
#include "somod/formats/behaviour.h"
#include "somod/runtime/run.h"

namespace somod::modeler {

namespace {

QString q(const std::string& s) {
  return QString::fromStdString(s);
}

/// Sets a cell's text only when it differs (a run's frames mostly change nothing).
void setCell(QTreeWidgetItem* item, int column, const QString& text) {
  if (item->text(column) != text) item->setText(column, text);
}

QString stepText(const runtime::StepModel& s) {
  using Kind = formats::MissionStep::Kind;
  switch (s.kind) {
    case Kind::Find:
      return QObject::tr("find %1 within %2 m").arg(q(s.className)).arg(s.within, 0, 'f', 1);
    case Kind::Use:
      return QObject::tr("use %1").arg(q(s.behaviour));
    case Kind::Goto:
      return s.place.empty() ? QObject::tr("goto %1 %2 m")
                                   .arg(s.point.x(), 0, 'f', 2)
                                   .arg(s.point.y(), 0, 'f', 2)
                             : QObject::tr("goto %1").arg(q(s.place));
    case Kind::Wait:
      return QObject::tr("wait %1 s").arg(s.seconds, 0, 'f', 1);
    case Kind::Comment:
      break;
  }
  return QString();
}

const runtime::ObjectModel& objectOf(const runtime::Model& model, int instance) {
  return model.objects.at(std::size_t(model.instances.at(std::size_t(instance)).object));
}

}  // namespace

QString describeAgent(const RunFrame& frame, int agent) {
  const runtime::Model& model = *frame.model;
  const runtime::AgentModel& am = model.agents.at(std::size_t(agent));
  const runtime::AgentState& a = frame.state.agents.at(std::size_t(agent));
  static const char* const kStatus[] = {"idle", "running", "completed", "failed"};
  QString text = QObject::tr("<b>%1</b> at %2 s — mission %3 %4")
                     .arg(q(am.name))
                     .arg(frame.state.time, 0, 'f', 2)
                     .arg(q(am.missionName), kStatus[int(a.mission.status)]);
  if (a.mission.status == runtime::MissionState::Status::Failed && !a.mission.failure.empty())
    text += QObject::tr(": %1").arg(q(a.mission.failure).toHtmlEscaped());
  if (const runtime::TaskModel* task = runtime::currentTask(model, frame.state, agent)) {
    text += QObject::tr("<br>task <b>%1</b>, step %2 of %3")
                .arg(q(task->name))
                .arg(a.mission.step + 1)
                .arg(task->steps.size());
    if (a.mission.step < int(task->steps.size()))
      text +=
          QStringLiteral(": ") + stepText(task->steps[std::size_t(a.mission.step)]).toHtmlEscaped();
  }
  if (a.run.active && !a.run.stack.empty() && a.run.instance >= 0) {
    const runtime::ObjectModel& om = objectOf(model, a.run.instance);
    const runtime::RunState::Frame& f = a.run.stack.back();
    const runtime::BehaviourModel& b = om.behaviours.at(std::size_t(f.behaviour));
    text += QObject::tr("<br>behaviour <b>%1</b> of %2, instruction %3 of %4")
                .arg(q(b.name), q(runtime::instanceName(model, a.run.instance)))
                .arg(f.ip + 1)
                .arg(b.instructions.size());
    if (f.ip < int(b.instructions.size()))
      text += QStringLiteral(" (%1)").arg(
          QString::fromLatin1(formats::opName(b.instructions[std::size_t(f.ip)].op)));
  }
  static const char* const kModes[] = {"idle", "resting", "reaching", "holding"};
  QStringList arms;
  for (std::size_t k = 0; k < a.arms.size() && k < am.body.arms.size(); ++k)
    arms << QStringLiteral("%1 %2").arg(
        QString::fromLatin1(formats::handName(am.body.arms[k].side)),
        QString::fromLatin1(kModes[int(a.arms[k].mode)]));
  text += QObject::tr("<br>%1; pose %2, %3 m, %4°; %5; holds %6 kg")
              .arg(a.walk.active ? QObject::tr("walking") : QObject::tr("standing"))
              .arg(a.x, 0, 'f', 2)
              .arg(a.y, 0, 'f', 2)
              .arg(std::remainder(a.yaw, 2 * M_PI) * 180.0 / M_PI, 0, 'f', 0)
              .arg(arms.join(QStringLiteral(", ")))
              .arg(a.heldMass, 0, 'f', 2);
  return text;
}

QString describeClaims(const RunFrame& frame, int agent) {
  const runtime::Model& model = *frame.model;
  const runtime::AgentState& a = frame.state.agents.at(std::size_t(agent));
  QString text;
  if (a.run.active && a.run.instance >= 0) {
    text = QObject::tr("holds <b>%1</b> of %2")
               .arg(q(runtime::runningBehaviour(model, frame.state, agent)),
                    q(runtime::instanceName(model, a.run.instance)));
    if (a.run.positionInstance >= 0 && a.run.position >= 0)
      text += QObject::tr(", position %1 of %2")
                  .arg(q(objectOf(model, a.run.positionInstance)
                             .positions.at(std::size_t(a.run.position))
                             .name),
                       q(runtime::instanceName(model, a.run.positionInstance)));
  } else {
    text = QObject::tr("holds no claim");
  }
  const QStringList refused = std::size_t(agent) < frame.refusals.size()
                                  ? frame.refusals[std::size_t(agent)]
                                  : QStringList();
  if (refused.isEmpty()) return text + QObject::tr("; none refused");
  text += QObject::tr("; refused %n time(s):", nullptr, int(refused.size()));
  for (int i = std::max(0, int(refused.size()) - 4); i < int(refused.size()); ++i)
    text += QStringLiteral("<br>&nbsp;&nbsp;") + refused[i].toHtmlEscaped();
  return text;
}

AgentInspector::AgentInspector(WorldDocument* document, QWidget* parent)
    : QWidget(parent),
      document_(document),
      agent_(new QLabel(this)),
      claims_(new QLabel(this)),
      retinas_(new PictureView(this)),
      retinasNote_(new QLabel(this)),
      percepts_(new QTableWidget(0, 5, this)),
      objects_(new QTreeWidget(this)) {
  agent_->setWordWrap(true);
  claims_->setWordWrap(true);
  agent_->setTextFormat(Qt::RichText);
  claims_->setTextFormat(Qt::RichText);
  percepts_->setHorizontalHeaderLabels(
      {tr("Class"), tr("Object"), tr("Whole/part"), tr("Confidence"), tr("Position (m)")});
  percepts_->horizontalHeader()->setStretchLastSection(true);
  percepts_->verticalHeader()->hide();
  percepts_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  objects_->setHeaderLabels({tr("Object / variable"), tr("Value")});
  objects_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(agent_);
  layout->addWidget(claims_);
  layout->addWidget(retinas_, 1);
  layout->addWidget(retinasNote_);
  layout->addWidget(new QLabel(tr("Perceived:"), this));
  layout->addWidget(percepts_, 1);
  layout->addWidget(new QLabel(tr("Objects:"), this));
  layout->addWidget(objects_, 2);
  connect(document, &WorldDocument::currentItemChanged, this, &AgentInspector::refresh);
  refresh();
}

void AgentInspector::setFrame(std::shared_ptr<const RunFrame> frame) {
  frame_ = std::move(frame);
  refresh();
}

QString AgentInspector::agentText() const {
  return agent_->text();
}

void AgentInspector::refresh() {
  const WorldItem item = document_->currentItem();
  const bool agent = frame_ && item.kind == WorldItem::Kind::Agent &&
                     item.index < int(frame_->state.agents.size());
  agent_->setText(agent ? describeAgent(*frame_, item.index) : tr("Select an agent."));
  claims_->setText(agent ? describeClaims(*frame_, item.index) : QString());
  const bool look = agent && frame_->look && frame_->lookAgent == item.index;
  retinas_->setImage(look ? lookPicture(*frame_->look, 420) : QImage());
  retinas_->setVisible(look);
  retinasNote_->setText(look ? tr("Its retinas now: left and right overview, regions (attended in "
                                  "orange), foveal view.")
                        : agent ? tr("Retinas: shown in a live run of an agent that perceives "
                                     "through them.")
                                : QString());
  percepts_->setRowCount(0);
  if (agent) {
    const runtime::AgentState& a = frame_->state.agents[std::size_t(item.index)];
    for (const runtime::Percept& p : a.percepts) {
      const int row = percepts_->rowCount();
      percepts_->insertRow(row);
      const QStringList cells = {
          p.classIndex >= 0 ? q(frame_->model->classes[std::size_t(p.classIndex)]) : tr("unknown"),
          q(runtime::instanceName(*frame_->model, p.instance)), p.whole ? tr("whole") : tr("part"),
          QString::number(p.confidence, 'f', 2),
          QStringLiteral("%1, %2, %3")
              .arg(p.position.x(), 0, 'f', 2)
              .arg(p.position.y(), 0, 'f', 2)
              .arg(p.position.z(), 0, 'f', 2)};
      for (int c = 0; c < cells.size(); ++c)
        percepts_->setItem(row, c, new QTableWidgetItem(cells[c]));
    }
  }
  // The objects' variables, and who uses which behaviour: updated in place, so that a run's
  // frames keep the user's scrolling and folding (and cost no new items).
  if (!frame_) {
    objects_->clear();
    return;
  }
  const runtime::Model& model = *frame_->model;
  const int count = int(std::min(model.instances.size(), frame_->state.instances.size()));
  const bool fresh = objects_->topLevelItemCount() != count;
  if (fresh) objects_->clear();
  for (int i = 0; i < count; ++i) {
    const runtime::ObjectModel& om = objectOf(model, i);
    const runtime::InstanceState& is = frame_->state.instances[std::size_t(i)];
    QStringList users;
    for (std::size_t b = 0; b < is.behaviourUsers.size() && b < om.behaviours.size(); ++b)
      for (int user : is.behaviourUsers[b])
        users << QStringLiteral("%1 (%2)").arg(q(model.agents.at(std::size_t(user)).name),
                                               q(om.behaviours[b].name));
    QTreeWidgetItem* top = fresh ? new QTreeWidgetItem(objects_) : objects_->topLevelItem(i);
    setCell(top, 0, q(model.instances[std::size_t(i)].name));
    setCell(top, 1, users.join(", "));
    const int variables = int(std::min(om.variables.size(), is.variables.size()));
    if (top->childCount() != variables) qDeleteAll(top->takeChildren());
    for (int v = 0; v < variables; ++v) {
      QTreeWidgetItem* row = v < top->childCount() ? top->child(v) : new QTreeWidgetItem(top);
      setCell(row, 0, q(om.variables[std::size_t(v)].name));
      setCell(row, 1, q(formats::valueToText(is.variables[std::size_t(v)])));
      const auto& initial = model.instances[std::size_t(i)].initialVariables;
      const bool changed = std::size_t(v) < initial.size() &&
                           !(is.variables[std::size_t(v)] == initial[std::size_t(v)]);
      if (row->font(1).bold() != changed) {
        QFont font = row->font(1);
        font.setBold(changed);
        row->setFont(1, font);
      }
    }
  }
  if (fresh) objects_->expandAll();
}

}  // namespace somod::modeler
