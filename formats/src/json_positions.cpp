#include "somod/formats/json_positions.h"

#include <cstdint>

namespace somod::formats {

std::string escapePointerToken(std::string_view token) {
  std::string out;
  out.reserve(token.size());
  for (char c : token) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

std::string pointerJoin(const std::string& parent, std::string_view key) {
  return parent + "/" + escapePointerToken(key);
}

std::string pointerJoin(const std::string& parent, std::size_t index) {
  return parent + "/" + std::to_string(index);
}

// One pass over the text, tracking line and column. It assumes nothing about validity:
// on anything unexpected it stops, keeping what it indexed so far.
class PositionScanner {
 public:
  PositionScanner(std::string_view text, PositionIndex& index, int depthLimit)
      : text_(text), index_(index), depthLimit_(depthLimit) {}

  void run() {
    skipSpace();
    if (pos_ < text_.size()) value("", 1);
  }

 private:
  bool ok() const { return !failed_ && pos_ < text_.size(); }
  TextPosition here() const { return {line_, column_, pos_}; }

  void advance() {
    const unsigned char c = static_cast<unsigned char>(text_[pos_++]);
    if (c == '\n') {
      ++line_;
      column_ = 1;
    } else if ((c & 0xC0) != 0x80) {
      ++column_;  // count code points, not continuation bytes
    }
  }

  void skipSpace() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c != ' ' && c != '\t' && c != '\n' && c != '\r') break;
      advance();
    }
  }

  void value(const std::string& pointer, int depth) {
    if (!ok()) return;
    if (depth > index_.maxDepth_) index_.maxDepth_ = depth;
    if (depth > depthLimit_) {
      index_.tooDeepAt_ = here();  // stop before recursion can exhaust the stack
      failed_ = true;
      return;
    }
    index_.values_.emplace(pointer, here());
    const char c = text_[pos_];
    if (c == '{') {
      object(pointer, depth);
    } else if (c == '[') {
      array(pointer, depth);
    } else if (c == '"') {
      std::string ignored;
      string(ignored);
    } else {
      scalar();
    }
  }

  void object(const std::string& pointer, int depth) {
    advance();  // '{'
    skipSpace();
    if (ok() && text_[pos_] == '}') {
      advance();
      return;
    }
    while (ok()) {
      if (text_[pos_] != '"') {
        failed_ = true;
        return;
      }
      const TextPosition keyStart = here();
      std::string key;
      string(key);
      const std::string child = pointerJoin(pointer, key);
      if (!index_.keys_.emplace(child, keyStart).second)
        index_.duplicates_.emplace_back(child, keyStart);
      skipSpace();
      if (!ok() || text_[pos_] != ':') {
        failed_ = true;
        return;
      }
      advance();
      skipSpace();
      value(child, depth + 1);
      skipSpace();
      if (!ok()) return;
      if (text_[pos_] == ',') {
        advance();
        skipSpace();
      } else if (text_[pos_] == '}') {
        advance();
        return;
      } else {
        failed_ = true;
        return;
      }
    }
  }

  void array(const std::string& pointer, int depth) {
    advance();  // '['
    skipSpace();
    if (ok() && text_[pos_] == ']') {
      advance();
      return;
    }
    for (std::size_t i = 0; ok(); ++i) {
      value(pointerJoin(pointer, i), depth + 1);
      skipSpace();
      if (!ok()) return;
      if (text_[pos_] == ',') {
        advance();
        skipSpace();
      } else if (text_[pos_] == ']') {
        advance();
        return;
      } else {
        failed_ = true;
        return;
      }
    }
  }

  static void appendUtf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  bool hex4(std::uint32_t& out) {
    out = 0;
    for (int i = 0; i < 4; ++i) {
      if (pos_ >= text_.size()) return false;
      const char h = text_[pos_];
      std::uint32_t digit = 0;
      if (h >= '0' && h <= '9') {
        digit = static_cast<std::uint32_t>(h - '0');
      } else if (h >= 'a' && h <= 'f') {
        digit = static_cast<std::uint32_t>(h - 'a' + 10);
      } else if (h >= 'A' && h <= 'F') {
        digit = static_cast<std::uint32_t>(h - 'A' + 10);
      } else {
        return false;
      }
      out = out * 16 + digit;
      advance();
    }
    return true;
  }

  // Reads a string literal, decoding escapes into out (keys must match nlohmann's).
  void string(std::string& out) {
    advance();  // opening quote
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '"') {
        advance();
        return;
      }
      if (c != '\\') {
        out += c;
        advance();
        continue;
      }
      advance();
      if (pos_ >= text_.size()) break;
      const char e = text_[pos_];
      advance();
      switch (e) {
        case 'n': out += '\n'; break;
        case 't': out += '\t'; break;
        case 'r': out += '\r'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'u': {
          std::uint32_t cp = 0;
          if (!hex4(cp)) {
            failed_ = true;
            return;
          }
          if (cp >= 0xD800 && cp < 0xDC00 && pos_ + 1 < text_.size() && text_[pos_] == '\\' &&
              text_[pos_ + 1] == 'u') {
            advance();
            advance();
            std::uint32_t low = 0;
            if (!hex4(low)) {
              failed_ = true;
              return;
            }
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
          }
          appendUtf8(out, cp);
          break;
        }
        default: out += e;
      }
    }
    failed_ = true;  // unterminated
  }

  void scalar() {
    const std::size_t start = pos_;
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == ',' || c == '}' || c == ']' || c == ' ' || c == '\t' || c == '\n' || c == '\r')
        break;
      advance();
    }
    if (pos_ == start) failed_ = true;
  }

  std::string_view text_;
  PositionIndex& index_;
  int depthLimit_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
  bool failed_ = false;
};

PositionIndex PositionIndex::build(std::string_view text, int depthLimit) {
  PositionIndex index;
  PositionScanner(text, index, depthLimit).run();
  return index;
}

const PositionIndex& SourceText::index() const {
  std::call_once(once_, [this] { index_ = std::make_unique<PositionIndex>(PositionIndex::build(text_)); });
  return *index_;
}

bool PositionIndex::contains(const std::string& pointer) const {
  return values_.count(pointer) > 0;
}

TextPosition PositionIndex::value(const std::string& pointer) const {
  std::string p = pointer;
  while (true) {
    const auto it = values_.find(p);
    if (it != values_.end()) return it->second;
    if (p.empty()) return {};
    p.erase(p.rfind('/'));
  }
}

TextPosition PositionIndex::key(const std::string& pointer) const {
  const auto it = keys_.find(pointer);
  return it != keys_.end() ? it->second : value(pointer);
}

TextPosition PositionIndex::positionOf(std::string_view text, std::size_t offset) {
  TextPosition p{1, 1, offset};
  const std::size_t end = offset < text.size() ? offset : text.size();
  for (std::size_t i = 0; i < end; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++p.line;
      p.column = 1;
    } else if ((c & 0xC0) != 0x80) {
      ++p.column;
    }
  }
  return p;
}

}  // namespace somod::formats
