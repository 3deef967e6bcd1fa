// The parser of the behaviour language (grammar in docs/behaviour-language.md).
#include "behaviour_ops.h"
#include "somod/formats/behaviour_text.h"
#include "somod/formats/suggest.h"
#include "text_lexer.h"

namespace somod::formats {

namespace {

using detail::Tok;
using detail::TokenCursor;

const std::vector<std::string>& instructionWords() {
  static const std::vector<std::string> words = {
      "check", "wait", "set", "play", "join", "call", "goto", "look",
      "gesture", "attach", "release", "rest"};
  return words;
}

// Parses one instruction starting at the current token (not a comment or newline).
std::optional<Instruction> parseInstruction(TokenCursor& in) {
  const detail::Token head = in.peek();
  Instruction ins;
  ins.span = {head.line, head.column};
  if (head.kind != Tok::Ident) {
    in.error(head, "expected an instruction, found " + detail::describe(head));
    return std::nullopt;
  }
  const std::string word = in.next().text;
  if (word == "check") {
    ins.op = Op::Check;
    ins.condition = in.condition();
    if (!ins.condition) return std::nullopt;
  } else if (word == "wait") {
    if (in.acceptWord("until")) {
      ins.op = Op::WaitUntil;
      ins.condition = in.condition();
      if (!ins.condition) return std::nullopt;
      if (in.acceptWord("timeout")) {
        ins.timeout = in.expectNumber("a timeout in seconds");
        if (!ins.timeout) return std::nullopt;
      }
    } else {
      ins.op = Op::Wait;
      const std::optional<double> s = in.expectNumber("seconds or 'until'");
      if (!s) return std::nullopt;
      ins.seconds = *s;
    }
  } else if (word == "set") {
    ins.op = Op::Set;
    const std::optional<std::string> name = in.expectName("a variable name");
    if (!name) return std::nullopt;
    ins.target = *name;
    if (in.acceptPunct("=")) {
      ins.mode = SetMode::Assign;
    } else if (in.acceptPunct("+=")) {
      ins.mode = SetMode::Add;
    } else if (in.acceptPunct("-=")) {
      ins.mode = SetMode::Subtract;
    } else {
      in.error(in.peek(), "expected '=', '+=' or '-=' after 'set " + ins.target + "', found " +
                              detail::describe(in.peek()));
      return std::nullopt;
    }
    const std::optional<Value> v = in.literal();
    if (!v) return std::nullopt;
    ins.value = *v;
  } else if (word == "play") {
    ins.op = Op::Play;
    const std::optional<std::string> name = in.expectName("a command name");
    if (!name) return std::nullopt;
    ins.target = *name;
    if (in.acceptPunct("(")) {
      while (!in.isPunct(")")) {
        Argument arg;
        const std::optional<std::string> param = in.expectName("a parameter name");
        if (!param) return std::nullopt;
        arg.name = *param;
        if (!in.acceptPunct("=")) {
          in.error(in.peek(), "expected '=' after parameter '" + arg.name + "'");
          return std::nullopt;
        }
        const std::optional<double> v = in.expectNumber("a number");
        if (!v) return std::nullopt;
        arg.value = *v;
        ins.arguments.push_back(std::move(arg));
        if (!in.acceptPunct(",")) break;
      }
      if (!in.acceptPunct(")")) {
        in.error(in.peek(), "expected ')' to close the arguments of '" + ins.target + "'");
        return std::nullopt;
      }
    }
    if (in.acceptWord("nowait")) ins.wait = false;
  } else if (word == "join") {
    ins.op = Op::Join;
  } else if (word == "call" || word == "goto" || word == "look") {
    ins.op = word == "call" ? Op::Call : word == "goto" ? Op::Goto : Op::Look;
    const char* what = word == "call"   ? "a behaviour name"
                       : word == "goto" ? "a position name"
                                        : "a part or position name";
    const std::optional<std::string> name = in.expectName(what);
    if (!name) return std::nullopt;
    ins.target = *name;
  } else if (word == "gesture" || word == "attach") {
    ins.op = word == "gesture" ? Op::Gesture : Op::Attach;
    const std::optional<std::string> name =
        in.expectName(word == "gesture" ? "a gesture name" : "a part name");
    if (!name) return std::nullopt;
    ins.target = *name;
    const std::optional<Hand> hand = in.optionalHand();
    if (!hand) return std::nullopt;
    ins.hand = *hand;
  } else if (word == "release" || word == "rest") {
    ins.op = word == "release" ? Op::Release : Op::Rest;
    if (word == "release" && in.peek().kind == Tok::Ident && !in.isWord("hand"))
      ins.target = in.next().text;
    const std::optional<Hand> hand = in.optionalHand();
    if (!hand) return std::nullopt;
    ins.hand = *hand;
  } else {
    in.error(head, "unknown instruction '" + word + "'", didYouMean(word, instructionWords()));
    return std::nullopt;
  }
  return ins;
}

// Parses lines until "end" (when inBlock) or the end of the text.
std::vector<Instruction> parseBody(TokenCursor& in, bool inBlock) {
  std::vector<Instruction> out;
  while (true) {
    in.skipNewlines();
    if (in.atEnd() || (inBlock && in.isWord("end"))) break;
    if (inBlock && in.isWord("behaviour")) break;  // missing "end"; the caller reports it
    if (in.peek().kind == Tok::Comment) {
      Instruction c;
      c.op = Op::Comment;
      c.span = {in.peek().line, in.peek().column};
      c.comment = in.next().text;
      out.push_back(std::move(c));
      continue;
    }
    std::optional<Instruction> ins = parseInstruction(in);
    if (!ins) {
      in.skipLine();
      continue;
    }
    ins->comment = in.endLine(("'" + std::string(opName(ins->op)) + "'").c_str());
    out.push_back(std::move(*ins));
  }
  return out;
}

std::optional<Behaviour> parseBlock(TokenCursor& in) {
  const detail::Token head = in.next();  // "behaviour"
  Behaviour b;
  b.span = {head.line, head.column};
  const std::optional<std::string> name = in.expectName("a behaviour name");
  if (!name) {
    in.skipLine();
    return std::nullopt;
  }
  b.name = *name;
  while (!in.atLineEnd()) {
    if (in.acceptWord("capacity")) {
      const std::optional<std::int64_t> c = in.expectInteger("an agent count after 'capacity'");
      if (!c) break;
      b.capacity = static_cast<int>(*c);
    } else if (in.acceptWord("description")) {
      if (in.peek().kind != Tok::String) {
        in.error(in.peek(), "expected a quoted description");
        break;
      }
      b.description = in.next().text;
    } else if (in.acceptWord("when")) {
      b.precondition = in.condition();
      if (!b.precondition) break;
    } else {
      in.error(in.peek(), "expected 'capacity', 'description' or 'when', found " +
                              detail::describe(in.peek()));
      break;
    }
  }
  if (in.failed()) {
    in.skipLine();
  } else {
    b.comment = in.endLine("the behaviour header");
  }
  b.instructions = parseBody(in, true);
  if (!in.acceptWord("end")) {
    in.error(in.peek(), "missing 'end' of behaviour '" + b.name + "' begun at line " +
                            std::to_string(head.line));
  } else {
    in.endLine("'end'");
  }
  return b;
}

}  // namespace

BehavioursParse parseBehaviours(std::string_view text, const std::string& file) {
  BehavioursParse result;
  TokenCursor in(detail::tokenize(text, file, 1, result.diagnostics), file, result.diagnostics);
  while (true) {
    in.skipNewlines();
    if (in.atEnd()) break;
    if (in.peek().kind == Tok::Comment) {
      in.next();
      continue;
    }
    if (!in.isWord("behaviour")) {
      in.error(in.peek(), "expected 'behaviour', found " + detail::describe(in.peek()));
      in.skipLine();
      continue;
    }
    in.resetFailed();
    if (std::optional<Behaviour> b = parseBlock(in)) result.behaviours.push_back(std::move(*b));
  }
  return result;
}

InstructionsParse parseInstructions(std::string_view text, const std::string& file,
                                    int firstLine) {
  InstructionsParse result;
  TokenCursor in(detail::tokenize(text, file, firstLine, result.diagnostics), file,
                 result.diagnostics);
  result.instructions = parseBody(in, false);
  return result;
}

ConditionParse parseCondition(std::string_view text, const std::string& file) {
  ConditionParse result;
  TokenCursor in(detail::tokenize(text, file, 1, result.diagnostics), file, result.diagnostics);
  in.skipNewlines();
  std::optional<Condition> c = in.condition();
  if (c) {
    in.skipNewlines();
    if (!in.atEnd())
      in.error(in.peek(), "expected the end of the condition, found " + detail::describe(in.peek()));
    result.condition = std::move(*c);
  }
  return result;
}

}  // namespace somod::formats
