// Migrations of older object files, one version at a time, all registered in migrate.cpp.
#pragma once

#include <string>
#include <vector>

#include "somod/formats/common.h"
#include "somod/formats/diagnostics.h"
#include "somod/formats/export.h"

namespace somod::formats {

/// One registered upgrade of an object file's JSON from version `from` to `from + 1`.
struct MigrationStep {
  int from = 0;
  const char* summary = "";  ///< one line: what changed in that version
  /// Rewrites root in place; reports problems it cannot fix as diagnostics (pointer set).
  void (*apply)(Json& root, Diagnostics& diagnostics) = nullptr;
};

/// Every object migration, in version order.
SOMOD_FORMATS_EXPORT const std::vector<MigrationStep>& objectMigrations();

/// Upgrades root from fromVersion to the current version, step by step. Returns false when
/// no path exists (a version newer than this library, or older than the oldest step).
SOMOD_FORMATS_EXPORT bool migrateObjectJson(Json& root, int fromVersion, Diagnostics& diagnostics);

}  // namespace somod::formats
