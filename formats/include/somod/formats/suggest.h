// "Did you mean ...?" suggestions for misspelt names.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "somod/formats/export.h"

namespace somod::formats {

/// Levenshtein edit distance between two byte strings.
SOMOD_FORMATS_EXPORT int editDistance(std::string_view a, std::string_view b);

/// The candidate closest to name if it is close enough to be a likely typo (distance at
/// most max(1, size/3)); empty otherwise.
SOMOD_FORMATS_EXPORT std::string closestName(std::string_view name,
                                             const std::vector<std::string>& candidates);

/// "did you mean 'x'?" for the closest candidate, or empty.
SOMOD_FORMATS_EXPORT std::string didYouMean(std::string_view name,
                                            const std::vector<std::string>& candidates);

}  // namespace somod::formats
