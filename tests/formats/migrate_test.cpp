// Migration of older files: each golden input in migrate/ reads as the current version and
// writes exactly the expected file.
#include <gtest/gtest.h>

#include "somod/formats/io.h"
#include "somod/formats/migrate.h"
#include "test_util.h"

namespace somod::formats {
namespace {

const std::filesystem::path kDir = std::filesystem::path(SOMOD_TESTS_DIR) / "formats" / "migrate";

TEST(Migrate, StepsAreRegisteredInOrderUpToTheCurrentVersion) {
  const std::vector<MigrationStep>& steps = objectMigrations();
  ASSERT_FALSE(steps.empty());
  for (std::size_t i = 0; i < steps.size(); ++i) EXPECT_EQ(steps[i].from, static_cast<int>(i) + 1);
  EXPECT_EQ(steps.back().from + 1, kObjectFormatVersion);
}

TEST(Migrate, GoldenFilesUpgradeExactly) {
  const auto inputs = test::filesEnding(kDir, ".v1.smobj");
  ASSERT_FALSE(inputs.empty());
  for (const auto& input : inputs) {
    SCOPED_TRACE(input.string());
    ObjectRead r = readObjectFile(input.string());
    ASSERT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : formatDiagnostic(r.diagnostics.items()[0]));
    EXPECT_EQ(r.fileVersion, 1);
    EXPECT_EQ(r.object->version, kObjectFormatVersion);
    std::string expectedName = input.filename().string();
    expectedName.replace(expectedName.find(".v1.smobj"), 9, ".expected.smobj");
    EXPECT_EQ(writeObject(*r.object), test::slurp(kDir / expectedName));
  }
}

TEST(Migrate, BadScriptsInOldFilesAreReportedAtTheirMember) {
  const char* text = R"({"format": "somod-object", "version": 1,
    "description": {"name": "x", "class": "x"},
    "parts": [{"name": "p", "geometry": {"primitive": "sphere", "radius": 0.1}}],
    "behaviours": [{"name": "b", "script": "goto\nwait 1"}]})";
  ObjectRead r = readObjectText(text, "old.smobj");
  ASSERT_FALSE(r.ok());
  const Diagnostic& d = r.diagnostics.items()[0];
  EXPECT_EQ(d.pointer, "/behaviours/0/script");
  EXPECT_EQ(d.line, 4);
  EXPECT_EQ(d.message, "in the version 1 script: expected a position name, found the end of the line");
}

}  // namespace
}  // namespace somod::formats
