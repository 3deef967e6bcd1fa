// A compiled world's reachability check (compile_checks.cpp): places, object positions and
// agents' starts inside an object's footprint are errors naming the part. The footprints are
// bucketed in floor cells; these cases are the ones a bucketing could get wrong: negative
// coordinates, a part across cell seams, a part turned about z or tipped, two parts over one
// point (the first in order is named), and a part too large for the cells.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "somod/formats/io.h"
#include "somod/runtime/compile.h"

namespace somod::test {
namespace {

formats::ObjectInstance instance(const std::string& name, const std::string& file, double x,
                                 double y, double roll = 0.0, double yaw = 0.0) {
  formats::ObjectInstance o;
  o.name = name;
  o.file = file;
  o.pose.translation = formats::Vec3(x, y, 0.0);  // metres
  o.pose.rpy = formats::Vec3(roll, 0.0, yaw);     // radians
  return o;
}

// A one-part object of 100 m x 100 m x 0.3 m: a copy of the sample box, resized.
std::string platformFile() {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "somod-reachability-test";
  std::filesystem::create_directories(dir);
  std::ifstream in(std::string(SOMOD_SAMPLES_DIR) + "/objects/box.smobj");
  formats::Json object = formats::Json::parse(in);
  object["description"]["class"] = "platform";
  object["parts"][0]["geometry"]["size"] = {100.0, 100.0, 0.3};
  object["parts"][0]["transform"]["translation"] = {0.0, 0.0, 0.15};
  const std::string file = (dir / "platform.smobj").string();
  std::ofstream(file) << object.dump(2);
  return file;
}

TEST(Reachability, EveryPointInsideAFootprintIsFoundAndNoOther) {
  formats::WorldRead read =
      formats::readWorldFile(std::string(SOMOD_SAMPLES_DIR) + "/worlds/grasp.world.json");
  ASSERT_TRUE(read.ok());
  formats::WorldSpec w = *read.world;
  const std::string counter = "../objects/counter.smobj";
  w.objects.push_back(instance("west", counter, -10.3, -7.6));
  w.objects.push_back(instance("seam", counter, 3.0, 5.0));  // top over x 2.6-3.4, y 4.2-5.8
  w.objects.push_back(instance("turned", counter, 10.0, 10.0, 0.0, 0.7));
  w.objects.push_back(instance("first", counter, 20.0, 0.0));
  w.objects.push_back(instance("second", counter, 20.1, 0.0));
  w.objects.push_back(instance("tipped", counter, 30.0, 0.0, 0.3));
  w.objects.push_back(instance("platform", platformFile(), 200.0, 200.0));
  const auto place = [&](const std::string& name, double x, double y) {
    w.places.push_back({name, formats::Vec3(x, y, 0.0), 0.0, formats::Json::object()});
  };
  place("on_west", -10.3, -7.6);
  place("seam_low", 2.9, 4.99);
  place("seam_high", 3.1, 5.01);
  place("on_turned", 10.0, 10.0);
  place("beside_turned", 10.7, 9.9);  // in the turned top's world box, outside the top
  place("on_both", 20.05, 0.0);
  place("under_tipped", 30.0, 0.0);
  place("far_on_platform", 240.0, 240.0);
  place("clear", 50.0, 50.0);
  place("edge", 249.9, 150.1);  // the platform's far corner
  const runtime::CompileResult r = runtime::compileWorld(w);
  std::set<std::string> errors;
  for (const formats::Diagnostic& d : r.diagnostics.items())
    if (d.code == "unreachable") errors.insert(d.message);
  const std::set<std::string> expected{
      "place 'on_west' is inside west.top",
      "place 'seam_low' is inside seam.top",
      "place 'seam_high' is inside seam.top",
      "place 'on_turned' is inside turned.top",
      "place 'on_both' is inside first.top",
      "place 'under_tipped' is inside tipped.top",
      "place 'far_on_platform' is inside platform.body",
      "place 'edge' is inside platform.body",
      // The box's own stand-off position, 0.45 m from its centre, is on the platform too.
      "position 'front' of platform is inside platform.body: no agent can stand there",
  };
  EXPECT_EQ(errors, expected);
}

}  // namespace
}  // namespace somod::test
