// The gesture library: named hand postures (finger joint angles), from resources/ and
// from the user's own files.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "somod/formats/common.h"
#include "somod/formats/diagnostics.h"
#include "somod/formats/export.h"

namespace somod::formats {

/// Number of joint angles in a hand posture: thumb (opposition, abduction, flexion of its
/// two joints), then index, middle, ring and little finger (abduction, then flexion of
/// the proximal and middle joints); docs/format.md lists the order.
inline constexpr int kPostureJoints = 16;

/// One named posture.
struct NamedPosture {
  std::string name;
  std::string description;
  std::vector<double> joints;  ///< radians, kPostureJoints values
};

/// A set of named postures.
class SOMOD_FORMATS_EXPORT PostureLibrary {
 public:
  /// Reads a library file (JSON, "format": "somod-postures") and adds its postures;
  /// a later file's posture replaces an earlier one of the same name.
  Diagnostics load(const std::string& path);
  /// Adds or replaces one posture.
  void add(NamedPosture posture);
  /// The posture of that name, or null.
  const NamedPosture* find(std::string_view name) const;
  /// All names, in order of first addition.
  std::vector<std::string> names() const;
  /// All postures.
  const std::vector<NamedPosture>& postures() const { return postures_; }

 private:
  std::vector<NamedPosture> postures_;
};

}  // namespace somod::formats
