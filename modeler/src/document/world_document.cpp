#include "document/world_document.h"

#include <QDir>
#include <QFileInfo>

#include <filesystem>

#include "somod/formats/io.h"

namespace somod::modeler {

namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxMissionBytes = std::size_t{1} << 20;

/// path relative to base when it is not absolute already, lexically normal.
std::string resolved(const std::string& base, const std::string& path) {
  return (fs::path(base) / path).lexically_normal().string();
}

/// path (absolute) written relative to base, with forward slashes.
std::string relativeTo(const std::string& path, const std::string& base) {
  return fs::path(path).lexically_relative(base).generic_string();
}

}  // namespace

WorldDocument::WorldDocument(QObject* parent) : QObject(parent) {
  world_.name = "untitled";
  connect(&undoStack_, &QUndoStack::cleanChanged, this,
          [this](bool clean) { emit modifiedChanged(!clean); });
}

std::unique_ptr<WorldDocument> WorldDocument::load(const QString& path,
                                                   formats::Diagnostics& diagnostics) {
  formats::WorldRead read = formats::readWorldFile(path.toStdString());
  diagnostics.append(read.diagnostics);
  if (!read.world) return nullptr;
  auto document = std::make_unique<WorldDocument>();
  document->world_ = std::move(*read.world);
  document->filePath_ = QFileInfo(path).absoluteFilePath();
  document->world_.source.path = document->filePath_.toStdString();
  for (int i = 0; i < int(document->world_.agents.size()); ++i)
    document->readMission(document->missionPath(i), &diagnostics);
  return document;
}

void WorldDocument::readMission(const std::string& file, formats::Diagnostics* diagnostics) {
  if (file.empty() || missions_.count(file) > 0) return;
  formats::Diagnostics missing;
  const std::optional<std::string> text = formats::readTextFile(file, kMaxMissionBytes, missing);
  for (formats::Diagnostic d : missing.items()) {
    d.severity = formats::Severity::Warning;  // the editor can still write it
    if (diagnostics != nullptr) diagnostics->add(d);
  }
  // One that cannot be read starts empty, and is written when the world is saved.
  missions_[file] = text.value_or("");
  if (text) saved_[file] = *text;
}

std::string WorldDocument::absolute(const std::string& relative) const {
  return resolved(baseDirectory().toStdString(), relative);
}

std::string WorldDocument::missionPath(int agent) const {
  if (agent < 0 || agent >= int(world_.agents.size())) return {};
  const std::string& m = world_.agents[std::size_t(agent)].mission;
  return m.empty() ? std::string() : absolute(m);
}

std::string WorldDocument::missionText(const std::string& path) const {
  const auto it = missions_.find(path);
  return it == missions_.end() ? std::string() : it->second;
}

QString WorldDocument::baseDirectory() const {
  return filePath_.isEmpty() ? QDir::currentPath() : QFileInfo(filePath_).absolutePath();
}

QString WorldDocument::displayName() const {
  return filePath_.isEmpty() ? QStringLiteral("untitled.world.json")
                             : QFileInfo(filePath_).fileName();
}

formats::Diagnostics WorldDocument::save(const QString& path) {
  const QString target = QFileInfo(path).absoluteFilePath();
  const std::string oldBase = baseDirectory().toStdString();
  const std::string newBase = QFileInfo(target).absolutePath().toStdString();
  formats::WorldSpec out = world_;
  if (oldBase != newBase) {
    for (formats::ObjectInstance& o : out.objects)
      o.file = relativeTo(resolved(oldBase, o.file), newBase);
    for (formats::AgentSpec& a : out.agents)
      if (!a.mission.empty()) a.mission = relativeTo(resolved(oldBase, a.mission), newBase);
  }
  formats::Diagnostics diagnostics;
  // Missions first: a world is never saved naming a mission file that failed to be written.
  // Only the missions agents name: an undone agent leaves its text behind, unwritten.
  MissionTexts written;
  for (int i = 0; i < int(world_.agents.size()); ++i) {
    const std::string file = missionPath(i);
    if (file.empty() || written.count(file) > 0) continue;
    const std::string& text = missions_[file];
    const auto saved = saved_.find(file);
    if (saved != saved_.end() && saved->second == text) continue;
    formats::Diagnostics d = formats::writeFileAtomic(file, text);
    diagnostics.append(d);
    if (!d.hasErrors()) written[file] = text;
  }
  for (const auto& [file, text] : written) saved_[file] = text;
  if (diagnostics.hasErrors()) return diagnostics;
  diagnostics.append(formats::saveWorld(out, target.toStdString()));
  if (diagnostics.hasErrors()) return diagnostics;
  if (out != world_) {
    world_ = out;
    emit worldChanged(false);
  }
  if (target != filePath_) {
    filePath_ = target;
    emit filePathChanged(target);
  }
  // The text the file now holds anchors diagnostics' lines.
  formats::WorldRead reread = formats::readWorldFile(target.toStdString());
  world_.source = reread.world ? reread.world->source : formats::SourceInfo{};
  world_.source.path = target.toStdString();
  undoStack_.setClean();
  return diagnostics;
}

void WorldDocument::setWorld(const formats::WorldSpec& world) {
  const bool structural =
      world.objects.size() != world_.objects.size() || world.agents.size() != world_.agents.size();
  const formats::SourceInfo source = world_.source;
  world_ = world;
  world_.source = source;
  // A mission file named for the first time (an agent pointed at another file) is read.
  for (int i = 0; i < int(world_.agents.size()); ++i) readMission(missionPath(i), nullptr);
  fixCurrent();
  emit worldChanged(structural);
  emit changed();
}

void WorldDocument::setMissionText(const std::string& path, const std::string& text) {
  if (missionText(path) == text && missions_.count(path) > 0) return;
  missions_[path] = text;
  emit missionChanged(QString::fromStdString(path));
  emit changed();
}

void WorldDocument::setCurrentItem(WorldItem item) {
  if (!item.valid() || item.index >= worldItemCount(world_, item.kind)) item = WorldItem{};
  if (item == current_) return;
  current_ = item;
  emit currentItemChanged(item);
}

void WorldDocument::fixCurrent() {
  if (current_.valid() && current_.index >= worldItemCount(world_, current_.kind)) {
    current_ = WorldItem{};
    emit currentItemChanged(current_);
  }
}

bool isWorldFile(const QString& path) {
  return path.endsWith(QStringLiteral(".world.json"), Qt::CaseInsensitive);
}

int worldItemCount(const formats::WorldSpec& world, WorldItem::Kind kind) {
  switch (kind) {
    case WorldItem::Kind::Instance:
      return int(world.objects.size());
    case WorldItem::Kind::Agent:
      return int(world.agents.size());
    case WorldItem::Kind::None:
      break;
  }
  return 0;
}

}  // namespace somod::modeler
