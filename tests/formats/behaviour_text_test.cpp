// The behaviour language: one parser, one printer, exact round trips, and diagnostics that
// say line, column and what was expected.
#include <gtest/gtest.h>

#include "somod/formats/behaviour_text.h"

namespace somod::formats {
namespace {

const char* kCanonical =
    "behaviour open capacity 2 description \"open the door\" when state == closed and not (locked == true or jammed == true)  # header\n"
    "  # walk up first\n"
    "  goto front\n"
    "  look handle\n"
    "  gesture grasp_handle hand left\n"
    "  attach handle hand left\n"
    "  play ajar nowait  # turn while holding\n"
    "  play go_to(height=1.5, speed=0.25)\n"
    "  join\n"
    "  check power == on\n"
    "  wait until count >= 3 timeout 2.5\n"
    "  wait 0.5\n"
    "  set state = open\n"
    "  set count += 1\n"
    "  set level -= 0.5\n"
    "  set label = \"two words\"\n"
    "  call close\n"
    "  release handle hand left\n"
    "  release\n"
    "  rest hand right\n"
    "end\n";

TEST(BehaviourText, CanonicalTextRoundTripsExactly) {
  BehavioursParse p = parseBehaviours(kCanonical, "t.beh");
  ASSERT_TRUE(p.ok()) << (p.diagnostics.empty() ? "" : formatDiagnostic(p.diagnostics.items()[0]));
  ASSERT_EQ(p.behaviours.size(), 1u);
  const Behaviour& b = p.behaviours[0];
  EXPECT_EQ(b.name, "open");
  EXPECT_EQ(b.capacity, 2);
  EXPECT_EQ(b.description, "open the door");
  EXPECT_EQ(b.comment, "header");
  ASSERT_EQ(b.instructions.size(), 19u);
  EXPECT_EQ(printBehaviour(b), kCanonical);
}

TEST(BehaviourText, TreeFieldsAreWhatTheTextSays) {
  BehavioursParse p = parseBehaviours(kCanonical);
  ASSERT_TRUE(p.ok());
  const std::vector<Instruction>& in = p.behaviours[0].instructions;
  EXPECT_EQ(in[0].op, Op::Comment);
  EXPECT_EQ(in[0].comment, "walk up first");
  EXPECT_EQ(in[1].op, Op::Goto);
  EXPECT_EQ(in[1].target, "front");
  EXPECT_EQ(in[1].span.line, 3);
  EXPECT_EQ(in[1].span.column, 3);
  EXPECT_EQ(in[3].hand, Hand::Left);
  EXPECT_FALSE(in[5].wait);
  EXPECT_EQ(in[5].comment, "turn while holding");
  ASSERT_EQ(in[6].arguments.size(), 2u);
  EXPECT_EQ(in[6].arguments[1].name, "speed");
  EXPECT_DOUBLE_EQ(in[6].arguments[1].value, 0.25);
  EXPECT_EQ(in[9].op, Op::WaitUntil);
  ASSERT_TRUE(in[9].timeout.has_value());
  EXPECT_DOUBLE_EQ(*in[9].timeout, 2.5);
  EXPECT_EQ(in[9].condition->op, CompareOp::Ge);
  EXPECT_EQ(std::get<std::int64_t>(in[9].condition->value), 3);
  EXPECT_EQ(in[12].mode, SetMode::Add);
  EXPECT_EQ(std::get<std::int64_t>(in[12].value), 1);
  EXPECT_EQ(std::get<double>(in[13].value), 0.5);
  EXPECT_EQ(std::get<std::string>(in[14].value), "two words");
  EXPECT_TRUE(in[17].target.empty());
  // "and" binds tighter than "or"; "not" applies to the parenthesised group.
  const Condition& pre = *p.behaviours[0].precondition;
  ASSERT_EQ(pre.kind, Condition::Kind::All);
  ASSERT_EQ(pre.operands.size(), 2u);
  EXPECT_EQ(pre.operands[1].kind, Condition::Kind::Not);
  EXPECT_EQ(pre.operands[1].operands[0].kind, Condition::Kind::Any);
}

TEST(BehaviourText, TextAndJsonAreTheSameTree) {
  BehavioursParse p = parseBehaviours(kCanonical);
  ASSERT_TRUE(p.ok());
  const Json j = behaviourToJson(p.behaviours[0]);
  EXPECT_EQ(j["instructions"][1], Json::parse(R"({"op":"goto","position":"front"})"));
  EXPECT_EQ(j["instructions"][5],
            Json::parse(R"({"op":"play","command":"ajar","wait":false,"comment":"turn while holding"})"));
  EXPECT_EQ(j["instructions"][12], Json::parse(R"({"op":"set","variable":"count","mode":"+=","value":1})"));
}

TEST(BehaviourText, PrecedenceIsKeptByParentheses) {
  for (const char* text : {"a == 1 or (b == 2 and c == 3)", "(a == 1 or b == 2) and c == 3",
                           "not not a == 1", "not (a == 1 and b == 2)", "(a == 1 or b == 2) or c == 3",
                           "a == 1 and (b == 2 and c == 3)", "x != -2.5", "s == \"not\"", "e == on"}) {
    ConditionParse c = parseCondition(text);
    ASSERT_TRUE(c.ok()) << text;
    EXPECT_EQ(printCondition(c.condition), text);
    ConditionParse again = parseCondition(printCondition(c.condition));
    EXPECT_EQ(again.condition, c.condition) << text;
  }
  ConditionParse mixed = parseCondition("a == 1 or b == 2 and c == 3");
  ASSERT_EQ(mixed.condition.kind, Condition::Kind::Any);
  EXPECT_EQ(mixed.condition.operands[1].kind, Condition::Kind::All);
}

TEST(BehaviourText, EveryTreeFromJsonPrintsToTextThatParsesBack) {
  // A tree no text produced: a nested "any" inside an "any", and a string needing quotes.
  Condition inner;
  inner.kind = Condition::Kind::Any;
  for (const char* v : {"a", "b"}) {
    Condition c;
    c.variable = v;
    c.value = std::string("with space");
    inner.operands.push_back(c);
  }
  Condition outer;
  outer.kind = Condition::Kind::Any;
  outer.operands = {inner, inner.operands[0]};
  const std::string text = printCondition(outer);
  EXPECT_EQ(text, "(a == \"with space\" or b == \"with space\") or a == \"with space\"");
  ConditionParse back = parseCondition(text);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back.condition, outer);
}

struct BadLine {
  const char* text;
  int line, column;
  const char* message;
};

TEST(BehaviourText, ErrorsSayWhereAndWhat) {
  const BadLine cases[] = {
      {"goto", 1, 5, "expected a position name, found the end of the text"},
      {"gotoo front", 1, 1, "unknown instruction 'gotoo'"},
      {"check open = true", 1, 12, "expected a comparison (== != < <= > >=) after 'open', found '='"},
      {"wait until (a == 1", 1, 19, "expected ')' to close the '(' at column 12, found the end of the text"},
      {"set x 3", 1, 7, "expected '=', '+=' or '-=' after 'set x', found number 3"},
      {"play open(angle 2)", 1, 17, "expected '=' after parameter 'angle'"},
      {"gesture g hand middle", 1, 16, "expected left, right or any after 'hand', found 'middle'"},
      {"goto front\n  look\n", 2, 7, "expected a part or position name, found the end of the line"},
      {"wait 1 2", 1, 8, "expected the end of the line after 'wait', found number 2"},
      {"set s = \"open", 1, 9, "unterminated string"},
      {"look é", 1, 6, "unexpected non-ASCII character"},
      {"wait 1e999", 1, 6, "number '1e999' is out of range"},
  };
  for (const BadLine& c : cases) {
    InstructionsParse p = parseInstructions(c.text, "b.txt");
    ASSERT_FALSE(p.ok()) << c.text;
    const Diagnostic& d = p.diagnostics.items()[0];
    EXPECT_EQ(d.line, c.line) << c.text;
    EXPECT_EQ(d.column, c.column) << c.text;
    EXPECT_EQ(d.message, c.message) << c.text;
    EXPECT_EQ(d.file, "b.txt");
  }
  InstructionsParse typo = parseInstructions("gotoo front");
  EXPECT_EQ(typo.diagnostics.items()[0].suggestion, "did you mean 'goto'?");
}

TEST(BehaviourText, RecoversAtTheNextLine) {
  InstructionsParse p = parseInstructions("goto\nlook handle\nplay\nwait 1\n");
  EXPECT_EQ(p.diagnostics.count(Severity::Error), 2u);
  ASSERT_EQ(p.instructions.size(), 2u);
  EXPECT_EQ(p.instructions[0].op, Op::Look);
  EXPECT_EQ(p.instructions[1].op, Op::Wait);
}

TEST(BehaviourText, CommentsAreOneLineWhateverTheyHold) {
  // Found by the fuzzer: a carriage return inside a comment once broke the round trip.
  InstructionsParse p = parseInstructions("goto x  # a\rb\t c\r\n# \x01" "d\n");
  ASSERT_TRUE(p.ok());
  ASSERT_EQ(p.instructions.size(), 2u);
  EXPECT_EQ(p.instructions[0].comment, "a b\t c");
  EXPECT_EQ(p.instructions[1].comment, " d");
  const std::string printed = printInstructions(p.instructions);
  EXPECT_EQ(printed, "goto x  # a b\t c\n#  d\n");
  EXPECT_EQ(parseInstructions(printed).instructions, p.instructions);
}

TEST(BehaviourText, MissingEndIsReportedWithTheStartLine) {
  BehavioursParse p = parseBehaviours("behaviour a\n  goto x\nbehaviour b\n  wait 1\nend\n");
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.diagnostics.items()[0].message, "missing 'end' of behaviour 'a' begun at line 1");
  EXPECT_EQ(p.behaviours.size(), 2u);
}

TEST(BehaviourText, DeepNestingIsRefusedNotOverflowed) {
  std::string deep = "check ";
  for (int i = 0; i < 100000; ++i) deep += "(";
  InstructionsParse p = parseInstructions(deep);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.diagnostics.items()[0].message.find("nested deeper"), std::string::npos);
}

}  // namespace
}  // namespace somod::formats
