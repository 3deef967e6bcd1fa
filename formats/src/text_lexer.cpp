#include "text_lexer.h"

#include <charconv>
#include <cmath>

namespace somod::formats::detail {

namespace {

bool identStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool identChar(char c) { return identStart(c) || (c >= '0' && c <= '9'); }
bool digit(char c) { return c >= '0' && c <= '9'; }

constexpr int kMaxConditionDepth = 32;

}  // namespace

std::vector<Token> tokenize(std::string_view text, const std::string& file, int firstLine,
                            Diagnostics& diagnostics) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  int line = firstLine;
  int column = 1;
  auto report = [&](int l, int c, std::string message) {
    Diagnostic d;
    d.code = "syntax";
    d.file = file;
    d.line = l;
    d.column = c;
    d.message = std::move(message);
    diagnostics.add(std::move(d));
  };
  auto advance = [&](std::size_t n) {
    for (std::size_t k = 0; k < n && i < text.size(); ++k, ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
        ++column;
      }
    }
  };
  while (i < text.size()) {
    const char c = text[i];
    Token t;
    t.line = line;
    t.column = column;
    if (c == ' ' || c == '\t' || c == '\r') {
      advance(1);
      continue;
    }
    if (c == '\n') {
      t.kind = Tok::Newline;
      tokens.push_back(t);
      advance(1);
      continue;
    }
    if (c == '#') {
      std::size_t end = text.find('\n', i);
      if (end == std::string_view::npos) end = text.size();
      std::string body(text.substr(i + 1, end - i - 1));
      if (!body.empty() && body.back() == '\r') body.pop_back();  // CRLF line ends
      // A comment is one line of text: other control characters read as spaces (the
      // printer writes them so too), and one space after '#' is the separator.
      for (char& ch : body)
        if (static_cast<unsigned char>(ch) < 0x20 && ch != '\t') ch = ' ';
      if (!body.empty() && body[0] == ' ') body.erase(0, 1);
      t.kind = Tok::Comment;
      t.text = std::move(body);
      tokens.push_back(std::move(t));
      advance(end - i);
      continue;
    }
    if (identStart(c)) {
      std::size_t end = i;
      while (end < text.size() && identChar(text[end])) ++end;
      t.kind = Tok::Ident;
      t.text = std::string(text.substr(i, end - i));
      tokens.push_back(std::move(t));
      advance(end - i);
      continue;
    }
    if (digit(c) || (c == '-' && i + 1 < text.size() && digit(text[i + 1]))) {
      std::size_t end = i + 1;
      bool real = false;
      while (end < text.size() && digit(text[end])) ++end;
      if (end + 1 < text.size() && text[end] == '.' && digit(text[end + 1])) {
        real = true;
        ++end;
        while (end < text.size() && digit(text[end])) ++end;
      }
      if (end < text.size() && (text[end] == 'e' || text[end] == 'E')) {
        std::size_t e = end + 1;
        if (e < text.size() && (text[e] == '+' || text[e] == '-')) ++e;
        if (e < text.size() && digit(text[e])) {
          real = true;
          end = e;
          while (end < text.size() && digit(text[end])) ++end;
        }
      }
      const std::string_view number = text.substr(i, end - i);
      t.text = std::string(number);
      if (real) {
        t.kind = Tok::Real;
        const auto r = std::from_chars(number.data(), number.data() + number.size(), t.real);
        if (r.ec != std::errc() || !std::isfinite(t.real)) {
          report(line, column, "number '" + t.text + "' is out of range");
          t.real = 0.0;
        }
      } else {
        t.kind = Tok::Integer;
        const auto r = std::from_chars(number.data(), number.data() + number.size(), t.integer);
        if (r.ec != std::errc()) {
          report(line, column, "integer '" + t.text + "' is out of range");
          t.integer = 0;
        }
        t.real = static_cast<double>(t.integer);
      }
      tokens.push_back(std::move(t));
      advance(end - i);
      continue;
    }
    if (c == '"') {
      std::string value;
      std::size_t k = i + 1;
      bool closed = false;
      while (k < text.size() && text[k] != '\n') {
        if (text[k] == '"') {
          closed = true;
          break;
        }
        if (text[k] == '\\' && k + 1 < text.size()) {
          const char e = text[k + 1];
          value += e == 'n' ? '\n' : e == 't' ? '\t' : e == 'r' ? '\r' : e;
          k += 2;
          continue;
        }
        value += text[k++];
      }
      if (!closed) {
        report(line, column, "unterminated string");
        advance(k - i);
        continue;
      }
      t.kind = Tok::String;
      t.text = std::move(value);
      tokens.push_back(std::move(t));
      advance(k + 1 - i);
      continue;
    }
    static const char* const kPuncts[] = {"==", "!=", "<=", ">=", "+=", "-=", "<", ">",
                                          "=",  "(",  ")",  ",",  ":"};
    bool matched = false;
    for (const char* p : kPuncts) {
      const std::string_view ps(p);
      if (text.substr(i, ps.size()) == ps) {
        t.kind = Tok::Punct;
        t.text = std::string(ps);
        tokens.push_back(std::move(t));
        advance(ps.size());
        matched = true;
        break;
      }
    }
    if (matched) continue;
    const auto byte = static_cast<unsigned char>(c);
    report(line, column,
           byte >= 0x20 && byte < 0x7F ? std::string("unexpected character '") + c + "'"
                                       : std::string("unexpected non-ASCII character"));
    advance(1);
    while (i < text.size() && (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) advance(1);
  }
  Token end;
  end.kind = Tok::End;
  end.line = line;
  end.column = column;
  tokens.push_back(end);
  return tokens;
}

std::string describe(const Token& token) {
  switch (token.kind) {
    case Tok::Ident: return "'" + token.text + "'";
    case Tok::Integer:
    case Tok::Real: return "number " + token.text;
    case Tok::String: return "a string";
    case Tok::Punct: return "'" + token.text + "'";
    case Tok::Newline: return "the end of the line";
    case Tok::Comment: return "a comment";
    case Tok::End: return "the end of the text";
  }
  return "something else";
}

std::string oneLineComment(const std::string& text) {
  std::string out = text;
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 && c != '\t') c = ' ';
  return out;
}

bool isReservedLiteral(std::string_view word) {
  return word == "true" || word == "false" || word == "and" || word == "or" || word == "not";
}

const Token& TokenCursor::peek(std::size_t ahead) const {
  const std::size_t at = pos_ + ahead;
  return at < tokens_.size() ? tokens_[at] : tokens_.back();
}

const Token& TokenCursor::next() {
  const Token& t = peek();
  if (pos_ < tokens_.size() - 1) ++pos_;
  return t;
}

bool TokenCursor::isWord(std::string_view word, std::size_t ahead) const {
  const Token& t = peek(ahead);
  return t.kind == Tok::Ident && t.text == word;
}

bool TokenCursor::isPunct(std::string_view punct, std::size_t ahead) const {
  const Token& t = peek(ahead);
  return t.kind == Tok::Punct && t.text == punct;
}

bool TokenCursor::acceptWord(std::string_view word) {
  if (!isWord(word)) return false;
  next();
  return true;
}

bool TokenCursor::acceptPunct(std::string_view punct) {
  if (!isPunct(punct)) return false;
  next();
  return true;
}

void TokenCursor::skipNewlines() {
  while (peek().kind == Tok::Newline) next();
}

void TokenCursor::skipLine() {
  while (peek().kind != Tok::Newline && peek().kind != Tok::End) next();
  if (peek().kind == Tok::Newline) next();
}

bool TokenCursor::atLineEnd() const {
  const Tok k = peek().kind;
  return k == Tok::Newline || k == Tok::Comment || k == Tok::End;
}

std::string TokenCursor::endLine(const char* context) {
  std::string comment;
  if (peek().kind == Tok::Comment) comment = next().text;
  if (peek().kind == Tok::Newline) {
    next();
  } else if (peek().kind != Tok::End) {
    error(peek(), "expected the end of the line after " + std::string(context) + ", found " +
                      describe(peek()));
    skipLine();
  }
  return comment;
}

void TokenCursor::error(const Token& at, std::string message, std::string suggestion) {
  failed_ = true;
  Diagnostic d;
  d.code = "syntax";
  d.file = file_;
  d.line = at.line;
  d.column = at.column;
  d.message = std::move(message);
  d.suggestion = std::move(suggestion);
  diagnostics_.add(std::move(d));
}

std::optional<std::string> TokenCursor::expectName(const char* what) {
  if (peek().kind != Tok::Ident) {
    error(peek(), std::string("expected ") + what + ", found " + describe(peek()));
    return std::nullopt;
  }
  return next().text;
}

std::optional<double> TokenCursor::expectNumber(const char* what) {
  if (peek().kind != Tok::Integer && peek().kind != Tok::Real) {
    error(peek(), std::string("expected ") + what + ", found " + describe(peek()));
    return std::nullopt;
  }
  return next().real;
}

std::optional<std::int64_t> TokenCursor::expectInteger(const char* what) {
  if (peek().kind != Tok::Integer) {
    error(peek(), std::string("expected ") + what + ", found " + describe(peek()));
    return std::nullopt;
  }
  return next().integer;
}

std::optional<Value> TokenCursor::literal() {
  const Token& t = peek();
  switch (t.kind) {
    case Tok::Integer: return Value(next().integer);
    case Tok::Real: return Value(next().real);
    case Tok::String: return Value(next().text);
    case Tok::Ident:
      if (t.text == "true" || t.text == "false") return Value(next().text == "true");
      if (!isReservedLiteral(t.text)) return Value(next().text);
      [[fallthrough]];
    default:
      error(t, "expected a value (number, string, true, false or an enum value), found " +
                   describe(t));
      return std::nullopt;
  }
}

std::optional<Hand> TokenCursor::optionalHand() {
  if (!acceptWord("hand")) return Hand::Any;
  const Token& t = peek();
  if (t.kind == Tok::Ident) {
    if (const std::optional<Hand> h = parseHand(t.text)) {
      next();
      return h;
    }
  }
  error(t, "expected left, right or any after 'hand', found " + describe(t));
  return std::nullopt;
}

std::optional<Condition> TokenCursor::condition() { return disjunction(0); }

std::optional<Condition> TokenCursor::disjunction(int depth) {
  std::optional<Condition> first = conjunction(depth);
  if (!first || !isWord("or")) return first;
  Condition any;
  any.kind = Condition::Kind::Any;
  any.span = first->span;
  any.operands.push_back(std::move(*first));
  while (acceptWord("or")) {
    std::optional<Condition> more = conjunction(depth);
    if (!more) return std::nullopt;
    any.operands.push_back(std::move(*more));
  }
  return any;
}

std::optional<Condition> TokenCursor::conjunction(int depth) {
  std::optional<Condition> first = unary(depth);
  if (!first || !isWord("and")) return first;
  Condition all;
  all.kind = Condition::Kind::All;
  all.span = first->span;
  all.operands.push_back(std::move(*first));
  while (acceptWord("and")) {
    std::optional<Condition> more = unary(depth);
    if (!more) return std::nullopt;
    all.operands.push_back(std::move(*more));
  }
  return all;
}

std::optional<Condition> TokenCursor::unary(int depth) {
  const Token start = peek();
  if (depth > kMaxConditionDepth) {
    error(start, "condition nested deeper than " + std::to_string(kMaxConditionDepth) + " levels");
    return std::nullopt;
  }
  if (acceptWord("not")) {
    std::optional<Condition> inner = unary(depth + 1);
    if (!inner) return std::nullopt;
    Condition c;
    c.kind = Condition::Kind::Not;
    c.span = {start.line, start.column};
    c.operands.push_back(std::move(*inner));
    return c;
  }
  if (acceptPunct("(")) {
    std::optional<Condition> inner = disjunction(depth + 1);
    if (!inner) return std::nullopt;
    if (!acceptPunct(")")) {
      error(peek(), "expected ')' to close the '(' at column " + std::to_string(start.column) +
                        ", found " + describe(peek()));
      return std::nullopt;
    }
    return inner;
  }
  if (start.kind != Tok::Ident || isReservedLiteral(start.text)) {
    error(start, "expected a variable name, 'not' or '(', found " + describe(start));
    return std::nullopt;
  }
  Condition c;
  c.kind = Condition::Kind::Compare;
  c.span = {start.line, start.column};
  c.variable = next().text;
  const Token& opToken = peek();
  const std::optional<CompareOp> op =
      opToken.kind == Tok::Punct ? parseCompareOp(opToken.text) : std::nullopt;
  if (!op) {
    error(opToken, "expected a comparison (== != < <= > >=) after '" + c.variable + "', found " +
                       describe(opToken),
          opToken.kind == Tok::Punct && opToken.text == "=" ? "use '==' to compare" : "");
    return std::nullopt;
  }
  next();
  c.op = *op;
  std::optional<Value> value = literal();
  if (!value) return std::nullopt;
  c.value = std::move(*value);
  return c;
}

}  // namespace somod::formats::detail
