// Internal: JSON forms of the small value types, shared by the object and world writers.
#pragma once

#include "behaviour_json.h"
#include "somod/formats/common.h"

namespace somod::formats::detail {

/// [x, y, z].
OJson toJson(const Vec3& v);
/// {"translation": [...], "rpy": [...]} plus unknown members.
OJson toJson(const Transform& t);
/// The material's members in canonical order.
OJson toJson(const Material& m);

}  // namespace somod::formats::detail
