// Diagnostics: what the format library returns instead of printing or throwing.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "somod/formats/export.h"

namespace somod::formats {

/// How serious a diagnostic is; only errors make a file invalid.
enum class Severity { Error, Warning, Note };

/// The lower-case name of a severity: "error", "warning", "note".
SOMOD_FORMATS_EXPORT const char* severityName(Severity severity);

/// A position in a text: 1-based line and column (columns count Unicode code points).
struct TextPosition {
  int line = 0;         ///< 1-based; 0 when unknown
  int column = 0;       ///< 1-based; 0 when unknown
  std::size_t offset = 0;  ///< byte offset from the start of the text
};

/// One finding about one place in one file.
struct Diagnostic {
  Severity severity = Severity::Error;
  std::string code;        ///< stable identifier, e.g. "unknown-reference"
  std::string file;        ///< path as given by the caller; empty for in-memory text
  std::string pointer;     ///< RFC 6901 JSON pointer, empty for non-JSON text
  int line = 0;            ///< 1-based, 0 when unknown
  int column = 0;          ///< 1-based, 0 when unknown
  std::string message;     ///< what is wrong, in one sentence
  std::string suggestion;  ///< an obvious fix, e.g. "did you mean 'front'?"; may be empty
};

/// An ordered list of diagnostics with convenience queries.
class SOMOD_FORMATS_EXPORT Diagnostics {
 public:
  /// Appends one diagnostic.
  void add(Diagnostic diagnostic);
  /// Appends every diagnostic of another list.
  void append(const Diagnostics& other);
  /// True when at least one diagnostic is an error.
  bool hasErrors() const;
  /// Number of diagnostics of the given severity.
  std::size_t count(Severity severity) const;
  /// All diagnostics in the order they were added.
  const std::vector<Diagnostic>& items() const { return items_; }
  /// True when there are no diagnostics at all.
  bool empty() const { return items_.empty(); }
  /// Number of diagnostics.
  std::size_t size() const { return items_.size(); }
  /// Sorts by file, line, column (stable), for presentation.
  void sortByLocation();

 private:
  std::vector<Diagnostic> items_;
};

/// "file:line:col: error: message (did you mean ...?)", the compiler-style form.
SOMOD_FORMATS_EXPORT std::string formatDiagnostic(const Diagnostic& diagnostic);

/// The diagnostics as a JSON array (one object per diagnostic), for machines.
SOMOD_FORMATS_EXPORT std::string diagnosticsToJson(const std::vector<Diagnostic>& diagnostics);

}  // namespace somod::formats
