// The position index: JSON pointers to lines and columns.
#include <gtest/gtest.h>

#include "somod/formats/json_positions.h"

namespace somod::formats {
namespace {

TEST(Positions, ValuesAndKeys) {
  const char* text = "{\n  \"a\": [1, {\"b/c\": \"x\"}],\n  \"ü~\": true\n}";
  const PositionIndex index = PositionIndex::build(text);
  EXPECT_EQ(index.value("").line, 1);
  EXPECT_EQ(index.value("/a").line, 2);
  EXPECT_EQ(index.value("/a").column, 8);
  EXPECT_EQ(index.value("/a/1").column, 12);
  EXPECT_EQ(index.value("/a/1/b~1c").column, 20);
  EXPECT_EQ(index.key("/a/1/b~1c").column, 13);
  EXPECT_EQ(index.value("/\xC3\xBC~0").line, 3);
  EXPECT_EQ(index.value("/\xC3\xBC~0").column, 9) << "columns count code points";
  EXPECT_TRUE(index.contains("/a/0"));
  EXPECT_FALSE(index.contains("/a/2"));
}

TEST(Positions, MissingPointersFallBackToTheNearestAncestor) {
  const PositionIndex index = PositionIndex::build("{\"parts\": [\n  {\"name\": \"x\"}\n]}");
  EXPECT_EQ(index.value("/parts/0/mass").line, 2);
  EXPECT_EQ(index.value("/parts/0/mass").column, 3);
  EXPECT_EQ(index.value("/nothing/at/all").line, 1);
}

TEST(Positions, EscapedKeysMatchDecodedNames) {
  const PositionIndex index = PositionIndex::build(R"({"a\"b": 1, "\u00fc": 2, "\ud83d\ude00": 3})");
  EXPECT_TRUE(index.contains("/a\"b"));
  EXPECT_TRUE(index.contains("/\xC3\xBC"));
  EXPECT_TRUE(index.contains("/\xF0\x9F\x98\x80"));
}

TEST(Positions, DuplicatesAndDepthAreRecorded) {
  const PositionIndex dup = PositionIndex::build("{\"a\": 1,\n \"a\": 2}");
  ASSERT_EQ(dup.duplicateKeys().size(), 1u);
  EXPECT_EQ(dup.duplicateKeys()[0].second.line, 2);
  const PositionIndex deep = PositionIndex::build(std::string(1000, '['), 10);
  EXPECT_EQ(deep.tooDeepAt().column, 11);
}

TEST(Positions, MalformedTextStopsQuietly) {
  for (const char* text : {"{\"a\": ", "{\"a\" 1}", "[1, 2", "\"unterminated", "{\"a\": \"\\u12\"}", "}"}) {
    const PositionIndex index = PositionIndex::build(text);
    EXPECT_LE(index.size(), 3u) << text;
  }
}

TEST(Positions, OffsetsToPositions) {
  const TextPosition p = PositionIndex::positionOf("ab\ncd\xC3\xA9" "f", 7);
  EXPECT_EQ(p.line, 2);
  EXPECT_EQ(p.column, 4);
}

}  // namespace
}  // namespace somod::formats
