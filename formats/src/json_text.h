// Internal: from text to a JSON value plus a position index, with diagnostics for size,
// encoding, nesting and syntax.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "somod/formats/common.h"
#include "somod/formats/diagnostics.h"
#include "somod/formats/io.h"
#include "somod/formats/json_positions.h"

namespace somod::formats::detail {

/// A parsed JSON text and where its values are.
struct ParsedJson {
  std::optional<Json> root;
  std::shared_ptr<const SourceText> source;
};

/// Parses text (which names `path` in diagnostics) within the limits of options.
ParsedJson parseJsonText(std::string_view text, const std::string& path,
                         const ReadOptions& options, Diagnostics& diagnostics);

/// Byte offset of the first invalid UTF-8 sequence, or npos when the text is valid.
std::size_t findInvalidUtf8(std::string_view text);

/// The message with every byte outside printable ASCII written as \xNN.
std::string printable(std::string_view message);

/// Checks root["format"] and root["version"]; returns the version, or 0 after reporting.
int checkHeader(const Json& root, const char* formatName, int newestVersion,
                class ReadContext& context);

}  // namespace somod::formats::detail
