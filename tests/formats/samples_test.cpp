// Every file in samples/ loads, validates, and round-trips: load -> save -> load gives an
// equal definition, and the committed file is already canonical (save is byte-identical).
#include <gtest/gtest.h>

#include "somod/formats/io.h"
#include "somod/formats/mission.h"
#include "somod/formats/validator.h"
#include "test_util.h"

namespace somod::formats {
namespace {

std::string joined(const Diagnostics& d) {
  std::string out;
  for (const Diagnostic& x : d.items()) out += formatDiagnostic(x) + "\n";
  return out;
}

PostureLibrary defaultPostures() {
  PostureLibrary lib;
  const Diagnostics d = lib.load(std::string(SOMOD_RESOURCE_DIR) + "/gestures/postures.json");
  EXPECT_TRUE(d.empty()) << joined(d);
  return lib;
}

TEST(Samples, ThereAreTheObjectsThePaperUses) {
  for (const char* name : {"cone", "cylinder", "sphere", "box", "prism", "door", "drawer",
                           "printer", "lift", "chair"})
    EXPECT_TRUE(std::filesystem::exists(test::samples() / "objects" / (std::string(name) + ".smobj")))
        << name;
}

TEST(Samples, EveryObjectLoadsValidatesAndRoundTrips) {
  const PostureLibrary postures = defaultPostures();
  const auto files = test::filesEnding(test::samples() / "objects", ".smobj");
  ASSERT_GE(files.size(), 11u);
  int meshObjects = 0;
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    const std::string text = test::slurp(path);
    ObjectRead first = readObjectText(text, path.string());
    ASSERT_TRUE(first.ok()) << joined(first.diagnostics);
    EXPECT_TRUE(first.diagnostics.empty()) << joined(first.diagnostics);
    ValidateOptions options;
    options.postures = &postures;
    const Diagnostics v = validateObject(*first.object, options);
    EXPECT_TRUE(v.empty()) << joined(v);

    const std::string saved = writeObject(*first.object);
    EXPECT_EQ(saved, text) << "the committed file is not canonical: run somod fmt on it";
    ObjectRead second = readObjectText(saved, path.string());
    ASSERT_TRUE(second.ok()) << joined(second.diagnostics);
    EXPECT_EQ(*first.object, *second.object);
    EXPECT_EQ(writeObject(*second.object), saved);

    for (const Part& p : first.object->parts)
      if (p.geometry.kind == Geometry::Kind::Mesh) {
        ++meshObjects;
        break;
      }
    EXPECT_FALSE(first.object->parts.empty());
  }
  EXPECT_GE(meshObjects, 2) << "at least two samples use mesh files";
}

TEST(Samples, SavingToDiskIsAtomicAndRereadable) {
  const auto dir = test::tempDir("save");
  const auto source = test::samples() / "objects" / "door.smobj";
  ObjectRead read = readObjectFile(source.string());
  ASSERT_TRUE(read.ok());
  const auto target = dir / "door.smobj";
  const Diagnostics saved = saveObject(*read.object, target.string());
  EXPECT_TRUE(saved.empty()) << joined(saved);
  EXPECT_EQ(test::slurp(target), test::slurp(source));
  // No temporary files are left beside it.
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST(Samples, SavingIntoAMissingFolderFailsWithoutTouchingAnything) {
  ObjectRead read = readObjectFile((test::samples() / "objects" / "cone.smobj").string());
  ASSERT_TRUE(read.ok());
  const Diagnostics saved = saveObject(*read.object, "/nonexistent-folder/cone.smobj");
  ASSERT_TRUE(saved.hasErrors());
  EXPECT_EQ(saved.items()[0].code, "unwritable");
}

TEST(Samples, EveryMissionParsesAndPrintsBack) {
  const auto files = test::filesEnding(test::samples() / "missions", ".mission");
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    const std::string text = test::slurp(path);
    MissionParse parsed = parseMission(text, path.string());
    ASSERT_TRUE(parsed.ok()) << joined(parsed.diagnostics);
    EXPECT_EQ(printMission(parsed.mission), text) << "the committed mission is not canonical";
    MissionParse again = parseMission(printMission(parsed.mission));
    EXPECT_EQ(again.mission, parsed.mission);
  }
}

TEST(Samples, EveryWorldLoadsAndRoundTrips) {
  const auto files = test::filesEnding(test::samples() / "worlds", ".world.json");
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    const std::string text = test::slurp(path);
    WorldRead first = readWorldText(text, path.string());
    ASSERT_TRUE(first.ok()) << joined(first.diagnostics);
    EXPECT_TRUE(first.diagnostics.empty()) << joined(first.diagnostics);
    EXPECT_EQ(writeWorld(*first.world), text) << "the committed world is not canonical";
    WorldRead second = readWorldText(writeWorld(*first.world), path.string());
    ASSERT_TRUE(second.ok());
    EXPECT_EQ(*first.world, *second.world);
    for (const ObjectInstance& o : first.world->objects)
      EXPECT_TRUE(std::filesystem::exists(path.parent_path() / o.file)) << o.file;
  }
}

}  // namespace
}  // namespace somod::formats
