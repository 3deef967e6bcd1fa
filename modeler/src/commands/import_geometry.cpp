#include "commands/import_geometry.h"

#include <QDir>
#include <QFileInfo>

#include "commands/add_remove_item.h"
#include "commands/change_value.h"

namespace somod::modeler {

std::string identifierFrom(const QString& text) {
  std::string out;
  for (QChar c : text) out += (c.isLetterOrNumber() && c.unicode() < 128) ? char(c.unicode()) : '_';
  if (out.empty() || (out[0] >= '0' && out[0] <= '9')) out.insert(out.begin(), 'p');
  return out;
}

int importMeshParts(ObjectDocument* document, const QString& meshPath, const QStringList& nodes) {
  if (nodes.isEmpty()) return 0;
  const QString absolute = QFileInfo(meshPath).absoluteFilePath();
  const QString stored = document->filePath().isEmpty()
                             ? absolute
                             : QDir(document->baseDirectory()).relativeFilePath(absolute);
  document->undoStack()->beginMacro(
      QObject::tr("Import %1 (%n part(s))", nullptr, int(nodes.size()))
          .arg(QFileInfo(meshPath).fileName()));
  formats::SmartObject names = document->object();
  for (const QString& node : nodes) {
    formats::Part part;
    const QString base = node.isEmpty() ? QFileInfo(meshPath).completeBaseName() : node;
    part.name = uniqueName(names, ItemKind::Part, identifierFrom(base));
    names.parts.push_back(part);  // later nodes must not take the same name
    part.geometry.kind = formats::Geometry::Kind::Mesh;
    part.geometry.mesh = stored.toStdString();
    part.geometry.node = node.toStdString();
    part.mass = 1.0;
    document->undoStack()->push(new AddItemCommand(document, part));
  }
  document->undoStack()->endMacro();
  document->setCurrentItem(ItemRef{ItemKind::Part, int(document->object().parts.size()) - 1});
  return int(nodes.size());
}

int rebaseMeshPaths(ObjectDocument* document, const QString& newDirectory) {
  const QDir oldDir(document->baseDirectory());
  const QDir newDir(newDirectory);
  const formats::SmartObject& o = document->object();
  int changed = 0;
  for (int i = 0; i < int(o.parts.size()); ++i) {
    const formats::Geometry& g = o.parts[std::size_t(i)].geometry;
    if (g.kind != formats::Geometry::Kind::Mesh || g.mesh.empty()) continue;
    const QString mesh = QString::fromStdString(g.mesh);
    const QString target = QFileInfo(mesh).isAbsolute() ? mesh : oldDir.absoluteFilePath(mesh);
    const std::string rebased = QDir::cleanPath(newDir.relativeFilePath(target)).toStdString();
    if (rebased == g.mesh) continue;
    if (changed++ == 0)
      document->undoStack()->beginMacro(QObject::tr("Update mesh paths for the new folder"));
    edit<formats::Part>(document, i, QString(),
                        [&](formats::Part& p) { p.geometry.mesh = rebased; });
  }
  if (changed > 0) document->undoStack()->endMacro();
  return changed;
}

}  // namespace somod::modeler
