#include "json_text.h"

#include <cstdio>

#include "field_reader.h"

namespace somod::formats::detail {

std::size_t findInvalidUtf8(std::string_view text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char c = s[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t length = 0;
    std::uint32_t cp = 0;
    if ((c & 0xE0) == 0xC0) {
      length = 2;
      cp = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      length = 3;
      cp = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      length = 4;
      cp = c & 0x07;
    } else {
      return i;
    }
    if (i + length > n) return i;
    for (std::size_t k = 1; k < length; ++k) {
      if ((s[i + k] & 0xC0) != 0x80) return i;
      cp = (cp << 6) | (s[i + k] & 0x3F);
    }
    const bool overlong = (length == 2 && cp < 0x80) || (length == 3 && cp < 0x800) ||
                          (length == 4 && cp < 0x10000);
    if (overlong || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return i;
    i += length;
  }
  return std::string_view::npos;
}

std::string printable(std::string_view message) {
  std::string out;
  for (char ch : message) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7F) {
      out += ch;
    } else {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\x%02X", c);
      out += buffer;
    }
  }
  return out;
}

namespace {

void addAt(Diagnostics& diagnostics, const std::string& path, std::string_view text,
           std::size_t offset, std::string code, std::string message) {
  const TextPosition p = PositionIndex::positionOf(text, offset);
  Diagnostic d;
  d.code = std::move(code);
  d.file = path;
  d.line = p.line;
  d.column = p.column;
  d.message = std::move(message);
  diagnostics.add(std::move(d));
}

// Nesting depth (with where it first passes the limit) and the number of object members
// (colons outside strings), in one cheap pass over the bytes.
struct Shape {
  std::size_t tooDeepAt = std::string_view::npos;
  std::size_t members = 0;
};

Shape scanShape(std::string_view text, int limit) {
  Shape shape;
  int depth = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        inString = false;
      }
      continue;
    }
    switch (c) {
      case '"': inString = true; break;
      case ':': ++shape.members; break;
      case '{':
      case '[':
        if (++depth > limit) {
          shape.tooDeepAt = i;
          return shape;
        }
        break;
      case '}':
      case ']': --depth; break;
      default: break;
    }
  }
  return shape;
}

std::size_t countMembers(const Json& json) {
  std::size_t n = 0;
  if (json.is_object()) {
    n += json.size();
    for (const auto& item : json.items()) n += countMembers(item.value());
  } else if (json.is_array()) {
    for (const Json& e : json) n += countMembers(e);
  }
  return n;
}

// nlohmann's messages start "[json.exception.parse_error.101] parse error at line 1,
// column 2: "; we give our own position, so keep only what follows.
std::string syntaxMessage(const std::string& what) {
  std::string rest = what;
  const std::size_t column = rest.find("column ");
  if (column != std::string::npos) {
    const std::size_t colon = rest.find(": ", column);
    if (colon != std::string::npos) rest = rest.substr(colon + 2);
  } else if (rest.rfind("[json.exception.", 0) == 0) {
    const std::size_t close = rest.find("] ");
    if (close != std::string::npos) rest = rest.substr(close + 2);
  }
  return printable(rest);
}

}  // namespace

ParsedJson parseJsonText(std::string_view text, const std::string& path, const ReadOptions& options,
                         Diagnostics& diagnostics) {
  ParsedJson result;
  if (text.size() > options.maxFileBytes) {
    Diagnostic d;
    d.code = "too-large";
    d.file = path;
    d.message = "file is " + std::to_string(text.size()) + " bytes, more than the limit of " +
                std::to_string(options.maxFileBytes);
    diagnostics.add(std::move(d));
    return result;
  }
  const std::size_t bad = findInvalidUtf8(text);
  if (bad != std::string_view::npos) {
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[bad]));
    addAt(diagnostics, path, text, bad, "invalid-utf8",
          std::string("invalid UTF-8: byte ") + byte + " does not start a valid sequence");
    return result;
  }
  const Shape shape = scanShape(text, options.maxDepth);
  if (shape.tooDeepAt != std::string_view::npos) {
    addAt(diagnostics, path, text, shape.tooDeepAt, "too-deep",
          "nesting deeper than " + std::to_string(options.maxDepth) + " levels");
    return result;
  }
  try {
    result.root = Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    addAt(diagnostics, path, text, offset, "syntax", "invalid JSON: " + syntaxMessage(e.what()));
    return result;
  } catch (const Json::out_of_range& e) {
    // nlohmann says "number overflow parsing '1e999'": find that literal for a position.
    const std::string what = e.what();
    const std::size_t open = what.find('\'');
    const std::size_t close = what.rfind('\'');
    std::string literal;
    if (open != std::string::npos && close > open) literal = what.substr(open + 1, close - open - 1);
    const std::size_t at = literal.empty() ? 0 : text.find(literal);
    addAt(diagnostics, path, text, at == std::string_view::npos ? 0 : at, "out-of-range",
          "number " + printable(literal) + " is too large to be represented");
    return result;
  } catch (const std::exception& e) {
    addAt(diagnostics, path, text, 0, "syntax", "invalid JSON: " + printable(e.what()));
    return result;
  }
  auto source = std::make_shared<SourceText>(std::string(text));
  // nlohmann keeps the last of two equal keys silently; a member count lower than the
  // text's colons means that happened, and only then is the position index needed.
  if (countMembers(*result.root) != shape.members) {
    for (const auto& [pointer, at] : source->index().duplicateKeys()) {
      Diagnostic d;
      d.code = "duplicate-key";
      d.file = path;
      d.pointer = pointer;
      d.line = at.line;
      d.column = at.column;
      d.message = "member '" + printable(pointer.substr(pointer.rfind('/') + 1)) +
                  "' appears twice in one object";
      diagnostics.add(std::move(d));
    }
  }
  result.source = std::move(source);
  return result;
}

int checkHeader(const Json& root, const char* formatName, int newestVersion,
                ReadContext& context) {
  if (!root.is_object()) {
    context.error("", "wrong-type", "the file must hold a JSON object, not " + jsonKindName(root));
    return 0;
  }
  const auto format = root.find("format");
  if (format == root.end()) {
    context.error("", "missing-field",
                  std::string("missing \"format\": \"") + formatName + "\" at the root");
    return 0;
  }
  if (!format->is_string() || format->get<std::string>() != formatName) {
    context.error("/format", "wrong-format",
                  std::string("\"format\" must be \"") + formatName + "\", not " +
                      printable(format->dump()));
    return 0;
  }
  const auto version = root.find("version");
  if (version == root.end()) {
    context.error("", "missing-field", "missing integer \"version\" at the root");
    return 0;
  }
  if (!version->is_number_integer() || version->get<std::int64_t>() < 1) {
    context.error("/version", "wrong-type", "\"version\" must be a positive integer");
    return 0;
  }
  const std::int64_t v = version->get<std::int64_t>();
  if (v > newestVersion) {
    context.error("/version", "newer-version",
                  "version " + std::to_string(v) + " is newer than this somod reads (up to " +
                      std::to_string(newestVersion) + ")",
                  "upgrade somod");
    return 0;
  }
  return static_cast<int>(v);
}

}  // namespace somod::formats::detail
