// An in-memory world for the previews: the edited object at the origin and one stand-in
// agent in front of it, compiled straight into a runtime::Model (no files are written; the
// object is compiled with runtime::compileObject, the stand-in's mission "find CLASS; use
// BEHAVIOUR" is built as compiled steps).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "somod/formats/diagnostics.h"
#include "somod/formats/object.h"
#include "somod/formats/postures.h"
#include "somod/formats/world.h"
#include "somod/runtime/model.h"

namespace somod::modeler {

/// Where an agent stands on the floor.
struct FloorPose {
  double x = 0.0, y = 0.0;  ///< metres
  double yaw = 0.0;         ///< radians about z
};

/// What the preview world holds besides the object.
struct PreviewWorldOptions {
  std::string behaviour;          ///< the stand-in's mission uses it; empty: the agent only stands
  std::string body = "humanoid";  ///< a body preset of resources/bodies
  std::optional<FloorPose> agentStart;                            ///< default: standInStart
  formats::PerceptionSettings perception;                         ///< the stand-in's eyes
  std::vector<std::pair<std::string, formats::Value>> variables;  ///< initial value overrides
  const formats::PostureLibrary* postures = nullptr;  ///< default: the runtime's library
};

/// The instance of the object in a preview model and its stand-in agent.
inline constexpr int kPreviewInstance = 0;
inline constexpr int kPreviewAgent = 0;

/// Compiles the preview world of object; null with the reasons in diagnostics when the
/// object does not compile (or the body preset is unknown).
std::shared_ptr<const runtime::Model> buildPreviewWorld(const formats::SmartObject& object,
                                                        const PreviewWorldOptions& options,
                                                        formats::Diagnostics& diagnostics);

/// Where a stand-in agent starts to run behaviour: 1.5 m back from the first
/// position the behaviour walks to, along its approach, facing the object; without one, in
/// front of the object's -x side.
FloorPose standInStart(const runtime::ObjectModel& object, const std::string& behaviour);

/// The body presets there are (resources/bodies), sorted.
std::vector<std::string> bodyPresetNames();

}  // namespace somod::modeler
