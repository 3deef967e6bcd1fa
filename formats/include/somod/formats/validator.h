// Semantic checks over a loaded definition: references, names, domains, guards, cycles,
// ranges, files. Errors make a file invalid; warnings do not.
#pragma once

#include <string>
#include <vector>

#include "somod/formats/diagnostics.h"
#include "somod/formats/export.h"
#include "somod/formats/object.h"
#include "somod/formats/postures.h"
#include "somod/formats/world.h"

namespace somod::formats {

/// What the validator may consult beyond the object itself.
struct ValidateOptions {
  bool checkFiles = true;                   ///< referenced mesh files must exist
  const PostureLibrary* postures = nullptr; ///< named postures must exist here (if set)
};

/// Validates an object; diagnostics carry file, pointer, line and column.
SOMOD_FORMATS_EXPORT Diagnostics validateObject(const SmartObject& object,
                                                const ValidateOptions& options = {});

}  // namespace somod::formats
