// Internal: the canonical text form of JSON used by every writer.
#pragma once

#include <string>

#include "behaviour_json.h"

namespace somod::formats::detail {

/// Two-space indent; an object or array goes on one line when it holds only scalars (or
/// arrays of scalars) and fits in 100 columns; final newline. Deterministic for a value.
std::string dumpCanonical(const OJson& value);

}  // namespace somod::formats::detail
