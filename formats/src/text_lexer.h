// Internal: the lexer shared by the behaviour and mission languages, and the parsing
// helpers both parsers use (conditions, literals, hands).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "somod/formats/behaviour.h"
#include "somod/formats/diagnostics.h"

namespace somod::formats::detail {

/// Token kinds; newlines end statements.
enum class Tok { Ident, Integer, Real, String, Punct, Newline, Comment, End };

/// One token. text is the identifier, punctuation, decoded string or comment body.
struct Token {
  Tok kind = Tok::End;
  std::string text;
  double real = 0.0;        ///< Integer and Real
  std::int64_t integer = 0; ///< Integer
  int line = 1;
  int column = 1;
};

/// Splits a whole text into tokens, reporting bad characters and unterminated strings.
std::vector<Token> tokenize(std::string_view text, const std::string& file, int firstLine,
                            Diagnostics& diagnostics);

/// A cursor over tokens with the helpers both parsers share.
class TokenCursor {
 public:
  TokenCursor(std::vector<Token> tokens, std::string file, Diagnostics& diagnostics)
      : tokens_(std::move(tokens)), file_(std::move(file)), diagnostics_(diagnostics) {}

  const Token& peek(std::size_t ahead = 0) const;
  const Token& next();
  bool atEnd() const { return peek().kind == Tok::End; }
  bool isWord(std::string_view word, std::size_t ahead = 0) const;
  bool isPunct(std::string_view punct, std::size_t ahead = 0) const;
  bool acceptWord(std::string_view word);
  bool acceptPunct(std::string_view punct);
  /// Skips newlines only (comments are significant to the parsers).
  void skipNewlines();
  /// Skips to just past the next newline (error recovery).
  void skipLine();
  /// True at a newline, a trailing comment, or the end.
  bool atLineEnd() const;
  /// Takes a trailing comment if one is there, then requires the end of the line.
  std::string endLine(const char* context);

  /// Reports an error at a token.
  void error(const Token& at, std::string message, std::string suggestion = "");
  /// Requires an identifier; reports "expected WHAT" otherwise.
  std::optional<std::string> expectName(const char* what);
  /// Requires a number (integer or real).
  std::optional<double> expectNumber(const char* what);
  /// Requires an integer.
  std::optional<std::int64_t> expectInteger(const char* what);
  /// Parses a condition (or, and, not, parentheses, comparisons).
  std::optional<Condition> condition();
  /// Parses a literal: number, string, true/false, or a bare identifier (an enum value).
  std::optional<Value> literal();
  /// Parses "hand left|right|any" if present.
  std::optional<Hand> optionalHand();

  bool failed() const { return failed_; }
  void resetFailed() { failed_ = false; }
  Diagnostics& diagnostics() { return diagnostics_; }

 private:
  std::optional<Condition> disjunction(int depth);
  std::optional<Condition> conjunction(int depth);
  std::optional<Condition> unary(int depth);

  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  std::string file_;
  Diagnostics& diagnostics_;
  bool failed_ = false;
};

/// How a token is described in "expected X, found Y" messages.
std::string describe(const Token& token);

/// A comment as the printers write it: one line, control characters as spaces (what the
/// lexer reads back from any printed comment).
std::string oneLineComment(const std::string& text);

/// Words that cannot be bare enum literals because they mean something else.
bool isReservedLiteral(std::string_view word);

}  // namespace somod::formats::detail
