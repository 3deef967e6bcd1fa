// Maps JSON pointers to line/column positions in the source text.
//
// nlohmann_json (3.11) keeps no positions for parsed values, so semantic diagnostics need
// an index built from the text itself: one linear scan recording where every value and
// every member key starts.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "somod/formats/diagnostics.h"
#include "somod/formats/export.h"

namespace somod::formats {

/// Where each value (and each object member's key) of a JSON text starts.
class SOMOD_FORMATS_EXPORT PositionIndex {
 public:
  /// Scans the text. On malformed text it indexes what precedes the fault and stops; past
  /// depthLimit levels of nesting it stops too and records where (see tooDeepAt()).
  static PositionIndex build(std::string_view text, int depthLimit = 256);

  /// The start of the value at the pointer, or of the nearest ancestor that exists.
  TextPosition value(const std::string& pointer) const;
  /// The start of the member key at the pointer (falls back to value()).
  TextPosition key(const std::string& pointer) const;
  /// True when the pointer names a value present in the text.
  bool contains(const std::string& pointer) const;
  /// Greatest nesting depth seen while scanning (at most depthLimit + 1).
  int maxDepth() const { return maxDepth_; }
  /// Where nesting first went past the depth limit; line 0 when it never did.
  TextPosition tooDeepAt() const { return tooDeepAt_; }
  /// Member keys that appeared twice in one object (pointer and second position).
  const std::vector<std::pair<std::string, TextPosition>>& duplicateKeys() const {
    return duplicates_;
  }
  /// Number of indexed values.
  std::size_t size() const { return values_.size(); }

  /// Line and column of a byte offset into a text (columns count code points).
  static TextPosition positionOf(std::string_view text, std::size_t offset);

 private:
  std::unordered_map<std::string, TextPosition> values_;
  std::unordered_map<std::string, TextPosition> keys_;
  int maxDepth_ = 0;
  TextPosition tooDeepAt_;
  std::vector<std::pair<std::string, TextPosition>> duplicates_;
  friend class PositionScanner;
};

/// A file's text kept beside its definition, so that diagnostics found later (by the
/// validator, say) can still say line and column. The index is built on first use only:
/// clean files never pay for it.
class SOMOD_FORMATS_EXPORT SourceText {
 public:
  explicit SourceText(std::string text) : text_(std::move(text)) {}
  /// The text as read.
  const std::string& text() const { return text_; }
  /// The position index of the text (built once, thread-safe).
  const PositionIndex& index() const;

 private:
  std::string text_;
  mutable std::once_flag once_;
  mutable std::unique_ptr<PositionIndex> index_;
};

/// Escapes one reference token for a JSON pointer ("~" -> "~0", "/" -> "~1").
SOMOD_FORMATS_EXPORT std::string escapePointerToken(std::string_view token);

/// Joins a parent pointer and a member key.
SOMOD_FORMATS_EXPORT std::string pointerJoin(const std::string& parent, std::string_view key);

/// Joins a parent pointer and an array index.
SOMOD_FORMATS_EXPORT std::string pointerJoin(const std::string& parent, std::size_t index);

}  // namespace somod::formats
