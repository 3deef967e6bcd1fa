#include "resources.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace somod::modeler {

QString resourceDirectory() {
  const QString fromEnv = qEnvironmentVariable("SOMOD_RESOURCE_DIR");
  if (!fromEnv.isEmpty()) return fromEnv;
  const QStringList candidates = {
      QCoreApplication::applicationDirPath() + QStringLiteral("/../share/somod"),
      QStringLiteral(SOMOD_SOURCE_RESOURCE_DIR)};
  for (const QString& dir : candidates)
    if (QFileInfo(dir + QStringLiteral("/schema")).isDir()) return QDir(dir).canonicalPath();
  return QStringLiteral(SOMOD_INSTALL_RESOURCE_DIR);
}

QString defaultPostureFile() {
  return resourceDirectory() + QStringLiteral("/gestures/postures.json");
}

}  // namespace somod::modeler
