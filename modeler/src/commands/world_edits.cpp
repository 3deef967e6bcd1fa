#include "commands/world_edits.h"

#include <QFileInfo>

#include <filesystem>

#include "commands/command_ids.h"

namespace somod::modeler {

ChangeWorldCommand::ChangeWorldCommand(WorldDocument* document, formats::WorldSpec after,
                                       QString field, const QString& text, QUndoCommand* parent)
    : QUndoCommand(text, parent),
      document_(document),
      before_(document->world()),
      after_(std::move(after)),
      field_(std::move(field)) {}

void ChangeWorldCommand::setMission(const std::string& path, const std::string& text) {
  missionPath_ = path;
  if (document_->missions().count(path) > 0) missionBefore_ = document_->missionText(path);
  missionAfter_ = text;
}

void ChangeWorldCommand::redo() {
  if (!missionPath_.empty()) document_->setMissionText(missionPath_, missionAfter_);
  document_->setWorld(after_);
}

void ChangeWorldCommand::undo() {
  document_->setWorld(before_);
  if (!missionPath_.empty()) document_->setMissionText(missionPath_, missionBefore_.value_or(""));
}

int ChangeWorldCommand::id() const {
  return kChangeWorldId;
}

bool ChangeWorldCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const ChangeWorldCommand*>(other);
  if (field_.isEmpty() || o->field_ != field_ || !o->missionPath_.empty() || !missionPath_.empty())
    return false;
  after_ = o->after_;
  setObsolete(after_ == before_);
  return true;
}

namespace {

int nextDragSerial() {
  static int serial = 0;
  return ++serial;
}

}  // namespace

WorldDrag::WorldDrag(WorldDocument* document, WorldItem item, bool rotation)
    : document_(document),
      item_(item),
      start_(document->world()),
      // The serial keeps two drags of one item apart in the undo stack.
      field_(QStringLiteral("drag#%1").arg(nextDragSerial())) {
  const std::size_t i = std::size_t(item.index);
  const std::string& name =
      item.kind == WorldItem::Kind::Instance ? start_.objects.at(i).name : start_.agents.at(i).name;
  text_ = (rotation ? QObject::tr("Turn %1") : QObject::tr("Move %1"))
              .arg(QString::fromStdString(name));
}

void WorldDrag::update(formats::WorldSpec world) {
  if (world == document_->world()) return;
  document_->undoStack()->push(new ChangeWorldCommand(document_, std::move(world), field_, text_));
}

EditMissionCommand::EditMissionCommand(WorldDocument* document, std::string path, std::string text,
                                       int session, QUndoCommand* parent)
    : QUndoCommand(
          QObject::tr("Edit mission %1").arg(QFileInfo(QString::fromStdString(path)).fileName()),
          parent),
      document_(document),
      path_(std::move(path)),
      before_(document->missionText(path_)),
      after_(std::move(text)),
      session_(session) {}

void EditMissionCommand::redo() {
  document_->setMissionText(path_, after_);
}

void EditMissionCommand::undo() {
  document_->setMissionText(path_, before_);
}

int EditMissionCommand::id() const {
  return kEditMissionId;
}

bool EditMissionCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const EditMissionCommand*>(other);
  if (o->session_ != session_ || o->path_ != path_) return false;
  after_ = o->after_;
  setObsolete(after_ == before_);
  return true;
}

std::string unusedWorldName(const formats::WorldSpec& world, const std::string& stem) {
  auto used = [&](const std::string& name) {
    for (const formats::ObjectInstance& o : world.objects)
      if (o.name == name) return true;
    for (const formats::AgentSpec& a : world.agents)
      if (a.name == name) return true;
    return false;
  };
  if (!used(stem)) return stem;
  for (int i = 2;; ++i) {
    const std::string name = stem + "_" + std::to_string(i);
    if (!used(name)) return name;
  }
}

int addInstance(WorldDocument* document, const std::string& file, const Eigen::Vector3d& at) {
  formats::WorldSpec w = document->world();
  formats::ObjectInstance o;
  o.file = file;
  o.name = unusedWorldName(w, std::filesystem::path(file).stem().string());
  o.pose.translation = at;
  w.objects.push_back(o);
  const int index = int(w.objects.size()) - 1;
  document->undoStack()->push(
      new ChangeWorldCommand(document, std::move(w), {},
                             QObject::tr("Add instance %1").arg(QString::fromStdString(o.name))));
  document->setCurrentItem({WorldItem::Kind::Instance, index});
  return index;
}

int addAgent(WorldDocument* document, const std::string& preset, const Eigen::Vector3d& at) {
  formats::WorldSpec w = document->world();
  formats::AgentSpec a;
  a.name = unusedWorldName(w, "agent");
  a.body = preset;
  a.pose.translation = Eigen::Vector3d(at.x(), at.y(), 0.0);
  a.mission = a.name + ".mission";
  w.agents.push_back(a);
  const int index = int(w.agents.size()) - 1;
  const std::string path =
      (std::filesystem::path(document->baseDirectory().toStdString()) / a.mission)
          .lexically_normal()
          .string();
  auto* command = new ChangeWorldCommand(
      document, std::move(w), {}, QObject::tr("Add agent %1").arg(QString::fromStdString(a.name)));
  if (document->missions().count(path) == 0)
    command->setMission(path, "mission " + a.name + "\n\ntask stand\n  wait 1.0\nend\n");
  document->undoStack()->push(command);
  document->setCurrentItem({WorldItem::Kind::Agent, index});
  return index;
}

bool removeWorldItem(WorldDocument* document, WorldItem item) {
  if (!item.valid() || item.index >= worldItemCount(document->world(), item.kind)) return false;
  formats::WorldSpec w = document->world();
  QString name;
  if (item.kind == WorldItem::Kind::Instance) {
    name = QString::fromStdString(w.objects[std::size_t(item.index)].name);
    w.objects.erase(w.objects.begin() + item.index);
  } else {
    name = QString::fromStdString(w.agents[std::size_t(item.index)].name);
    w.agents.erase(w.agents.begin() + item.index);
  }
  document->setCurrentItem({});
  document->undoStack()->push(
      new ChangeWorldCommand(document, std::move(w), {}, QObject::tr("Remove %1").arg(name)));
  return true;
}

}  // namespace somod::modeler
