#include "preview/world_compile.h"

#include <QDir>
#include <QTemporaryDir>

#include <map>

#include "somod/formats/io.h"
#include "somod/runtime/compile.h"

namespace somod::modeler {

std::shared_ptr<const runtime::Model> compileDocumentWorld(const WorldDocument& document,
                                                           formats::Diagnostics& diagnostics) {
  formats::WorldSpec spec = document.world();
  spec.source.path = QDir(document.baseDirectory()).filePath(document.displayName()).toStdString();
  if (!document.filePath().isEmpty()) spec.source.path = document.filePath().toStdString();
  QTemporaryDir temp;
  std::map<std::string, std::string> real;  // temporary file -> the mission file it stands for
  for (int i = 0; i < int(spec.agents.size()); ++i) {
    const std::string file = document.missionPath(i);
    if (file.empty()) continue;
    if (!temp.isValid()) {
      formats::Diagnostic d;
      d.file = file;
      d.message = "cannot make a temporary folder for the mission texts";
      diagnostics.add(d);
      return nullptr;
    }
    const std::string copy =
        QDir(temp.path()).filePath(QString::number(i) + ".mission").toStdString();
    const formats::Diagnostics written = formats::writeFileAtomic(copy, document.missionText(file));
    if (written.hasErrors()) {
      diagnostics.append(written);
      return nullptr;
    }
    real[copy] = file;
    spec.agents[std::size_t(i)].mission = copy;
  }
  // Positions in the world file stay those of the document's text (the source is kept).
  runtime::CompileResult result = runtime::compileWorld(spec);
  for (formats::Diagnostic d : result.diagnostics.items()) {
    const auto it = real.find(d.file);
    if (it != real.end()) d.file = it->second;
    for (const auto& [copy, file] : real) {
      for (std::size_t at = d.message.find(copy); at != std::string::npos;
           at = d.message.find(copy, at + file.size()))
        d.message.replace(at, copy.size(), file);
    }
    diagnostics.add(d);
  }
  return result.ok() ? result.model : nullptr;
}

QStringList worldClasses(const runtime::Model& model) {
  QStringList out;
  for (const std::string& c : model.classes) out << QString::fromStdString(c);
  return out;
}

}  // namespace somod::modeler
