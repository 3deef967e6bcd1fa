// Compiling definitions into the immutable model, with the same diagnostics as formats.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "somod/formats/diagnostics.h"
#include "somod/formats/postures.h"
#include "somod/formats/world.h"
#include "somod/runtime/export.h"
#include "somod/runtime/model.h"

namespace somod::runtime {

/// What compiling may consult.
struct CompileOptions {
  std::string resourceDir;  ///< bodies/, gestures/ (default: resourceDir())
  const formats::PostureLibrary* postures = nullptr;  ///< default: the library in resourceDir
  int segments = 32;                                  ///< tessellation of round primitives
};

/// A compiled world (null when there were errors) and every diagnostic found.
struct CompileResult {
  std::shared_ptr<const Model> model;
  formats::Diagnostics diagnostics;
  bool ok() const { return model != nullptr && !diagnostics.hasErrors(); }
};

/// Compiles a world read from disk: object files, meshes, bodies and missions it names are
/// loaded relative to the world file.
SOMOD_RUNTIME_EXPORT CompileResult compileWorld(const formats::WorldSpec& world,
                                                const CompileOptions& options = {});
/// Reads and compiles a world file.
SOMOD_RUNTIME_EXPORT CompileResult compileWorldFile(const std::string& path,
                                                    const CompileOptions& options = {});

/// Compiles one object on its own (class index unset), e.g. for a preview.
SOMOD_RUNTIME_EXPORT std::optional<ObjectModel> compileObject(
    std::shared_ptr<const formats::SmartObject> object, const CompileOptions& options,
    MeshCache& meshes, formats::Diagnostics& diagnostics);

/// A body spec compiled: arms ordered left then right, each arm's reach computed.
SOMOD_RUNTIME_EXPORT BodyModel compileBody(const formats::BodySpec& spec);

/// The resource folder: $SOMOD_RESOURCE_DIR, else PREFIX/share/somod of the prefix this
/// library or the running executable is installed in, else the source tree's resources/.
SOMOD_RUNTIME_EXPORT std::string resourceDir();

/// The default gesture library (resources/gestures/postures.json plus $SOMOD_POSTURES).
SOMOD_RUNTIME_EXPORT const formats::PostureLibrary& defaultPostures(
    formats::Diagnostics* out = nullptr);

/// World poses of an object's parts for the given action values; placed parts (attached or
/// released) keep their own world pose and carry their children.
SOMOD_RUNTIME_EXPORT void partPoses(const ObjectModel& object, const Iso3& instancePose,
                                    const std::vector<double>& actionValues,
                                    const std::vector<std::optional<Iso3>>& placed,
                                    std::vector<Iso3>& out);

}  // namespace somod::runtime
