// Internal: typed access to the members of one JSON object, with diagnostics that carry
// the member's pointer, line and column, and collection of unknown members.
#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "somod/formats/common.h"
#include "somod/formats/diagnostics.h"
#include "somod/formats/json_positions.h"

namespace somod::formats::detail {

/// Where diagnostics go and how pointers become line and column.
class ReadContext {
 public:
  ReadContext(std::string file, const SourceText* source, Diagnostics& diagnostics)
      : file_(std::move(file)), source_(source), diagnostics_(diagnostics) {}

  /// Adds a diagnostic at the value (or, with atKey, the member key) the pointer names.
  void report(Severity severity, const std::string& pointer, std::string code,
              std::string message, std::string suggestion = "", bool atKey = false);
  void error(const std::string& pointer, std::string code, std::string message,
             std::string suggestion = "") {
    report(Severity::Error, pointer, std::move(code), std::move(message), std::move(suggestion));
  }
  const std::string& file() const { return file_; }
  Diagnostics& diagnostics() { return diagnostics_; }

 private:
  std::string file_;
  const SourceText* source_;
  Diagnostics& diagnostics_;
};

/// "a string", "an array", ... for messages.
std::string jsonKindName(const Json& json);

/// The members of one JSON object. Every getter marks its key as known; extra() returns
/// the members that no getter asked for and that are not in the known list.
class Fields {
 public:
  /// json must be an object; if it is not, an error is reported and every getter gives
  /// its default.
  Fields(const Json& json, std::string pointer, ReadContext& context,
         std::initializer_list<const char*> known);
  Fields(const Json& json, std::string pointer, ReadContext& context,
         std::vector<std::string> known);

  bool valid() const { return object_ != nullptr; }
  bool has(const char* key) const;
  const std::string& pointer() const { return pointer_; }
  std::string pointerOf(const char* key) const { return pointerJoin(pointer_, key); }
  ReadContext& context() { return context_; }

  std::string string(const char* key, const std::string& fallback = "", bool required = false);
  double number(const char* key, double fallback, bool required = false);
  std::optional<double> optionalNumber(const char* key);
  int integer(const char* key, int fallback, bool required = false);
  std::optional<std::int64_t> optionalInteger(const char* key);
  bool boolean(const char* key, bool fallback);
  Vec3 vec3(const char* key, const Vec3& fallback, bool required = false);
  std::optional<Vec3> optionalVec3(const char* key);
  std::vector<std::string> strings(const char* key);
  std::vector<double> numbers(const char* key);
  Transform transform(const char* key);
  /// The raw member, or null when absent (reports a type error if present but not of kind).
  const Json* member(const char* key);
  const Json* array(const char* key);
  const Json* object(const char* key);

  /// The unknown members; each gets a warning (with a suggestion) unless it starts "x-".
  Json extra();

 private:
  void typeError(const char* key, const char* expected, const Json& got);

  const Json* object_ = nullptr;
  std::string pointer_;
  ReadContext& context_;
  std::vector<std::string> known_;
};

/// Reads a material object (or reports why it cannot).
Material readMaterial(const Json& json, const std::string& pointer, ReadContext& context);

}  // namespace somod::formats::detail
