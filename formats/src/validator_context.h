// Internal: shared state of one validation run.
#pragma once

#include <string>
#include <vector>

#include "field_reader.h"
#include "somod/formats/validator.h"

namespace somod::formats::detail {

/// Names of one feature class, for lookups and suggestions.
template <typename T>
std::vector<std::string> namesOf(const std::vector<T>& items) {
  std::vector<std::string> names;
  names.reserve(items.size());
  for (const T& item : items) names.push_back(item.name);
  return names;
}

/// The validator's view of one object plus where its findings go.
class Validation {
 public:
  Validation(const SmartObject& target, const ValidateOptions& settings, Diagnostics& out)
      : object(target),
        options(settings),
        report_(target.source.path, target.source.text.get(), out) {}

  void error(const std::string& pointer, std::string code, std::string message,
             std::string suggestion = "") {
    report_.report(Severity::Error, pointer, std::move(code), std::move(message),
                   std::move(suggestion));
  }
  void warning(const std::string& pointer, std::string code, std::string message,
               std::string suggestion = "") {
    report_.report(Severity::Warning, pointer, std::move(code), std::move(message),
                   std::move(suggestion));
  }
  /// Reports an unknown reference with a did-you-mean suggestion from candidates.
  void unknown(const std::string& pointer, const char* kind, const std::string& name,
               const std::vector<std::string>& candidates);

  const SmartObject& object;
  const ValidateOptions& options;

 private:
  ReadContext report_;
};

/// Checks the behaviours (instructions, conditions, calls).
void validateBehaviours(Validation& v);

}  // namespace somod::formats::detail
