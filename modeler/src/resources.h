// Where somod-modeler finds its resources (schema, gesture library), as the CLI does.
#pragma once

#include <QString>

namespace somod::modeler {

/// $SOMOD_RESOURCE_DIR, else <exe>/../share/somod when it holds schema/, else the source
/// tree's resources/ (a build that was not installed), else the install prefix's.
QString resourceDirectory();

/// The default gesture library file.
QString defaultPostureFile();

}  // namespace somod::modeler
