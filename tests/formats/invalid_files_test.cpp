// The golden folder of invalid files: each NAME.smobj in invalid/ must produce exactly the
// diagnostics listed in NAME.expected (one per line, compiler form, file as a bare name).
#include <gtest/gtest.h>

#include "somod/formats/io.h"
#include "somod/formats/validator.h"
#include "test_util.h"

namespace somod::formats {
namespace {

const std::filesystem::path kDir = std::filesystem::path(SOMOD_TESTS_DIR) / "formats" / "invalid";

std::string diagnose(const std::filesystem::path& path, const PostureLibrary& postures) {
  const std::string name = path.filename().string();
  ObjectRead read = readObjectText(test::slurp(path), name);
  Diagnostics all = read.diagnostics;
  if (read.ok()) {
    ValidateOptions options;
    options.postures = &postures;
    options.checkFiles = false;
    all.append(validateObject(*read.object, options));
  }
  all.sortByLocation();
  std::string out;
  for (const Diagnostic& d : all.items()) out += formatDiagnostic(d) + "\n";
  return out;
}

TEST(InvalidFiles, EachGivesExactlyItsExpectedDiagnostics) {
  PostureLibrary postures;
  ASSERT_TRUE(postures.load(std::string(SOMOD_RESOURCE_DIR) + "/gestures/postures.json").empty());
  const auto files = test::filesEnding(kDir, ".smobj");
  ASSERT_GE(files.size(), 15u);
  for (const auto& path : files) {
    SCOPED_TRACE(path.filename().string());
    auto expectedPath = path;
    expectedPath.replace_extension(".expected");
    ASSERT_TRUE(std::filesystem::exists(expectedPath)) << "missing " << expectedPath;
    const std::string actual = diagnose(path, postures);
    EXPECT_EQ(actual, test::slurp(expectedPath));
    EXPECT_NE(actual.find(": error: "), std::string::npos) << "an invalid file must have an error";
  }
}

}  // namespace
}  // namespace somod::formats
