// Worlds the benchmarks build in code: a clutter of sample primitives in front of one eye
// (retina and Z-buffer benchmarks), and a crowd of agents each with its own counter of
// primitives (runtime ticks).
#pragma once

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "somod/runtime/compile.h"
#include "somod/runtime/training.h"

namespace somod::bench {

/// Compiles a world built in code; throws with the first diagnostic when it does not.
inline std::shared_ptr<const runtime::Model> compiled(const formats::WorldSpec& w) {
  runtime::CompileResult r = runtime::compileWorld(w);
  if (!r.ok()) throw std::runtime_error(formats::formatDiagnostic(r.diagnostics.items()[0]));
  return r.model;
}

/// A perception model trained at set-up on the perceptible objects of `of`; null with
/// `error` when training fails.
inline std::shared_ptr<const runtime::PerceptionModel> trainedOn(
    const runtime::Model& of, const runtime::TrainingOptions& options, std::string& error) {
  std::vector<runtime::ObjectModel> objects;
  for (const runtime::ObjectModel& om : of.objects)
    if (om.perceptible) objects.push_back(om);
  runtime::TrainingReport report;
  return runtime::trainPerception(objects, options, report, error);
}

/// Makes an agent's retinas 64 x 64 images, the size the shipped 2D model was trained for.
inline void asShipped2D(formats::PerceptionSettings& s) {
  s.retina = "2d";
  s.width = s.height = 64;
}

/// An empty world whose relative paths resolve against samples/worlds.
inline formats::WorldSpec sampleWorld(const std::string& name) {
  formats::WorldSpec w;
  w.source.path = std::string(SOMOD_SAMPLES_DIR) + "/worlds/" + name + ".world.json";
  w.name = name;
  w.ambient = 0.4;
  formats::Light light;
  light.position = formats::Vec3(0.0, -2.0, 3.0);  // metres
  w.lights.push_back(light);
  return w;
}

/// `objects` sample primitives (cone, cylinder, sphere, box, prism in turn) standing on the
/// floor in rows 1 m apart from x = 1 m, 0.25 m apart across each row, and one agent at the
/// origin: the scenes of 10, 100 and 1,000 near objects.
inline std::shared_ptr<const runtime::Model> clutter(int objects) {
  static const char* const kShapes[] = {"cone", "cylinder", "sphere", "box", "prism"};
  formats::WorldSpec w = sampleWorld("clutter");
  const int rows = std::max(1, static_cast<int>(std::lround(std::sqrt(objects / 10.0))));
  const int perRow = (objects + rows - 1) / rows;
  for (int i = 0; i < objects; ++i) {
    formats::ObjectInstance o;
    o.name = "o" + std::to_string(i);
    o.file = std::string("../objects/") + kShapes[i % 5] + ".smobj";
    const int row = i / perRow, column = i % perRow;
    o.pose.translation = formats::Vec3(1.0 + row, 0.25 * (column - 0.5 * (perRow - 1)), 0.0);
    w.objects.push_back(o);
  }
  formats::AgentSpec a;
  a.name = "viewer";
  a.perception.perceiver = "oracle";
  w.agents.push_back(a);
  return compiled(w);
}

/// The eye the clutter is seen from, looking along +x: for a 1D strip 0.1 m above the floor
/// at the origin, so that the strip crosses every object in view; for a 2D image 1 m up and
/// pitched 0.35 rad down, so that the image shows the rows of objects from above.
inline Eigen::Isometry3d clutterEye(bool image = false) {
  Eigen::Isometry3d eye = Eigen::Isometry3d::Identity();
  eye.translation() = Eigen::Vector3d(0.0, 0.0, image ? 1.0 : 0.1);  // metres
  if (image) eye.linear() = Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return eye;
}

/// `agents` agents, each with the grasp mission and its own counter with a cone, a cylinder
/// and a sphere (four objects per agent), on a grid 4 m apart; every agent perceives with
/// `perceiver` ("oracle" or "retina", the shipped 1D model).
inline std::shared_ptr<const runtime::Model> crowd(int agents, const std::string& perceiver,
                                                   const std::string& modelFile = "",
                                                   double saccadeInterval = 0.0,
                                                   int saccadesPerTick = 0) {
  formats::WorldSpec w = sampleWorld("crowd");
  w.saccadesPerTick = saccadesPerTick;  // 0: no limit (perception.md, "Pacing")
  const int side = static_cast<int>(std::ceil(std::sqrt(agents)));
  for (int i = 0; i < agents; ++i) {
    const double x = 4.0 * (i % side), y = 4.0 * (i / side);  // metres
    auto place = [&](const std::string& name, double dx, double dy, double z) {
      formats::ObjectInstance o;
      o.name = name + std::to_string(i);
      o.file = "../objects/" + name + ".smobj";
      o.pose.translation = formats::Vec3(x + dx, y + dy, z);
      w.objects.push_back(o);
    };
    place("counter", 1.5, 0, 0);
    place("cone", 1.25, -0.5, 1.0);
    place("cylinder", 1.25, 0, 1.0);
    place("sphere", 1.25, 0.5, 1.0);
    formats::AgentSpec a;
    a.name = "agent" + std::to_string(i);
    a.pose.translation = formats::Vec3(x - 1.0, y, 0);
    a.perception.perceiver = perceiver;
    a.perception.range = 3.0;  // metres: its own counter only
    a.perception.noise = 0.02;
    a.perception.model = modelFile;                  // empty: the shipped model
    a.perception.saccadeInterval = saccadeInterval;  // seconds (perception.md, "Pacing")
    a.mission = "../missions/grasp.mission";
    w.agents.push_back(a);
  }
  w.places.push_back({"start", formats::Vec3(-1, 0, 0), 0.0, formats::Json::object()});
  return compiled(w);
}

}  // namespace somod::bench
