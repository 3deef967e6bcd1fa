// Hostile and broken input: every case ends in a diagnostic, never a crash, a hang or
// unbounded memory.
#include <gtest/gtest.h>

#include "somod/formats/io.h"
#include "test_util.h"

namespace somod::formats {
namespace {

std::string cone() { return test::slurp(test::samples() / "objects" / "cone.smobj"); }

const Diagnostic& firstError(const ObjectRead& r) {
  for (const Diagnostic& d : r.diagnostics.items())
    if (d.severity == Severity::Error) return d;
  static Diagnostic none;
  ADD_FAILURE() << "no error";
  return none;
}

TEST(Malformed, EveryTruncationOfASampleIsADiagnostic) {
  const std::string text = cone();
  for (std::size_t n = 0; n < text.size(); n += 7) {
    ObjectRead r = readObjectText(std::string_view(text).substr(0, n), "cone.smobj");
    ASSERT_FALSE(r.ok()) << "truncated at " << n;
    const Diagnostic& d = firstError(r);
    EXPECT_EQ(d.file, "cone.smobj");
    EXPECT_GT(d.line, 0) << "truncated at " << n << ": " << d.message;
  }
}

TEST(Malformed, SyntaxErrorsHaveLineAndColumn) {
  ObjectRead r = readObjectText("{\n  \"format\": \"somod-object\",\n  \"version\": 2,\n  oops\n}\n", "s.smobj");
  ASSERT_FALSE(r.ok());
  const Diagnostic& d = firstError(r);
  EXPECT_EQ(d.line, 4);
  EXPECT_EQ(d.column, 3);
  EXPECT_EQ(d.code, "syntax");
  EXPECT_EQ(d.message.rfind("invalid JSON: ", 0), 0u) << d.message;
}

TEST(Malformed, WrongTypesAreReportedAtTheValue) {
  std::string text = cone();
  const std::string from = "\"capacity\": 1";
  text.replace(text.find(from), from.size(), "\"capacity\": \"one\"");
  ObjectRead r = readObjectText(text, "t.smobj");
  ASSERT_FALSE(r.ok());
  const Diagnostic& d = firstError(r);
  EXPECT_EQ(d.pointer, "/positions/0/capacity");
  EXPECT_EQ(d.message, "'capacity' must be an integer, not a string");
  EXPECT_GT(d.line, 1);
  ASSERT_TRUE(r.object.has_value()) << "the rest of the object still loads for an editor";
  EXPECT_EQ(r.object->positions.size(), 1u);
}

TEST(Malformed, NonUtf8IsRefusedWithItsPosition) {
  std::string text = cone();
  const std::size_t at = text.find("Cone");
  text[at + 1] = static_cast<char>(0xFF);
  ObjectRead r = readObjectText(text, "u.smobj");
  ASSERT_FALSE(r.ok());
  const Diagnostic& d = firstError(r);
  EXPECT_EQ(d.code, "invalid-utf8");
  EXPECT_EQ(d.message, "invalid UTF-8: byte 0xFF does not start a valid sequence");
  EXPECT_EQ(d.line, 5);
  // Overlong encodings and lone surrogates are refused too.
  EXPECT_EQ(firstError(readObjectText("{\"a\": \"\xC0\xAF\"}")).code, "invalid-utf8");
  EXPECT_EQ(firstError(readObjectText("{\"a\": \"\xED\xA0\x80\"}")).code, "invalid-utf8");
}

TEST(Malformed, HugeNumbersAreOutOfRange) {
  std::string text = cone();
  const std::string from = "\"mass\": 0.25";
  text.replace(text.find(from), from.size(), "\"mass\": 1e999");
  ObjectRead r = readObjectText(text);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(firstError(r).code, "out-of-range");
  std::string big = cone();
  big.replace(big.find("\"capacity\": 1"), 13, "\"capacity\": 99999999999999999999999");
  ObjectRead r2 = readObjectText(big);
  ASSERT_FALSE(r2.ok());
  EXPECT_EQ(firstError(r2).pointer, "/positions/0/capacity");
}

TEST(Malformed, DeepNestingIsRefusedBeforeParsing) {
  std::string deep(200000, '[');
  ObjectRead r = readObjectText(deep, "deep.smobj");
  ASSERT_FALSE(r.ok());
  const Diagnostic& d = firstError(r);
  EXPECT_EQ(d.code, "too-deep");
  EXPECT_EQ(d.message, "nesting deeper than 64 levels");
  EXPECT_EQ(d.column, 65);
}

TEST(Malformed, FiftyMegabytesIsRefusedWithoutReadingIt) {
  const auto dir = test::tempDir("big");
  const auto path = dir / "big.smobj";
  {
    std::ofstream out(path, std::ios::binary);
    std::string chunk(1 << 20, ' ');
    chunk[0] = '{';
    for (int i = 0; i < 50; ++i) out << chunk;
    out << "}";
  }
  ObjectRead r = readObjectFile(path.string());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(firstError(r).code, "too-large");
  EXPECT_NE(firstError(r).message.find("52428801 bytes"), std::string::npos) << firstError(r).message;
  // The same text in memory is refused by size as well.
  EXPECT_EQ(firstError(readObjectText(test::slurp(path))).code, "too-large");
}

TEST(Malformed, DuplicateKeysAreErrors) {
  std::string text = cone();
  const std::string from = "\"mass\": 0.25,";
  text.replace(text.find(from), from.size(), "\"mass\": 0.25,\n      \"mass\": 3.0,");
  ObjectRead r = readObjectText(text, "d.smobj");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(firstError(r).code, "duplicate-key");
  EXPECT_EQ(firstError(r).pointer, "/parts/0/mass");
}

TEST(Malformed, HeaderProblems) {
  EXPECT_EQ(firstError(readObjectText("[]")).message, "the file must hold a JSON object, not an array");
  EXPECT_EQ(firstError(readObjectText("{}")).message, "missing \"format\": \"somod-object\" at the root");
  EXPECT_EQ(firstError(readObjectText(R"({"format": "somod-world", "version": 1})")).code, "wrong-format");
  EXPECT_EQ(firstError(readObjectText(R"({"format": "somod-object"})")).message,
            "missing integer \"version\" at the root");
  const ObjectRead newer = readObjectText(R"({"format": "somod-object", "version": 99})");
  EXPECT_EQ(firstError(newer).code, "newer-version");
  EXPECT_EQ(firstError(newer).suggestion, "upgrade somod");
  EXPECT_EQ(firstError(readObjectText("")).code, "syntax");
  EXPECT_EQ(firstError(readObjectText(std::string("\0\0", 2))).code, "syntax");
}

TEST(Malformed, UnreadableFilesSaySo) {
  EXPECT_EQ(firstError(readObjectFile("/nonexistent/file.smobj")).code, "unreadable");
  EXPECT_EQ(firstError(readObjectFile("/tmp")).message, "is a directory, not a file");
}

TEST(Malformed, WrongShapesEverywhereNeverCrash) {
  // Replace each value of the sample in turn with values of other kinds.
  const Json root = Json::parse(cone());
  const Json replacements[] = {Json(nullptr), Json(true), Json(-1), Json(1e308), Json("x"),
                               Json::array(), Json::object(), Json::array({1, 2})};
  std::vector<std::string> pointers;
  const Json flat = root.flatten();
  for (auto it = flat.begin(); it != flat.end(); ++it) pointers.push_back(it.key());
  std::size_t failures = 0;
  for (const std::string& p : pointers) {
    for (const Json& r : replacements) {
      Json copy = root;
      copy[Json::json_pointer(p)] = r;
      ObjectRead read = readObjectText(copy.dump());
      failures += read.ok() ? 0 : 1;
      for (const Diagnostic& d : read.diagnostics.items()) EXPECT_FALSE(d.message.empty());
    }
  }
  EXPECT_GT(failures, pointers.size());
}

}  // namespace
}  // namespace somod::formats
