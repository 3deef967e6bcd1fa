// Reading and writing object and world files. Readers and writers work on definitions
// only; they never print, never exit and never let an exception escape.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "somod/formats/diagnostics.h"
#include "somod/formats/export.h"
#include "somod/formats/object.h"
#include "somod/formats/world.h"

namespace somod::formats {

/// Limits that keep hostile input from costing unbounded time or memory.
struct ReadOptions {
  std::size_t maxFileBytes = std::size_t{16} << 20;  ///< larger files are refused
  int maxDepth = 64;                                  ///< deeper nesting is refused
};

/// The result of reading an object file. object is set whenever the text was JSON of the
/// right format and a known version, even when some members had errors (they are skipped),
/// so an editor can open a broken file; ok() says whether it is clean.
struct ObjectRead {
  std::optional<SmartObject> object;
  Diagnostics diagnostics;
  int fileVersion = 0;    ///< the version found in the file before migration
  bool ok() const { return object.has_value() && !diagnostics.hasErrors(); }
};

/// The result of reading a world file; same conventions as ObjectRead.
struct WorldRead {
  std::optional<WorldSpec> world;
  Diagnostics diagnostics;
  int fileVersion = 0;
  bool ok() const { return world.has_value() && !diagnostics.hasErrors(); }
};

/// Reads an object file from disk.
SOMOD_FORMATS_EXPORT ObjectRead readObjectFile(const std::string& path,
                                               const ReadOptions& options = {});
/// Reads an object from text; path names it in diagnostics and anchors relative files.
SOMOD_FORMATS_EXPORT ObjectRead readObjectText(std::string_view text, const std::string& path = "",
                                               const ReadOptions& options = {});
/// Reads a world file from disk.
SOMOD_FORMATS_EXPORT WorldRead readWorldFile(const std::string& path,
                                             const ReadOptions& options = {});
/// Reads a world from text.
SOMOD_FORMATS_EXPORT WorldRead readWorldText(std::string_view text, const std::string& path = "",
                                             const ReadOptions& options = {});

/// The canonical text of an object: stable key order, two-space indent, final newline.
/// Saving, loading and saving again gives the same bytes.
SOMOD_FORMATS_EXPORT std::string writeObject(const SmartObject& object);
/// The canonical text of a world.
SOMOD_FORMATS_EXPORT std::string writeWorld(const WorldSpec& world);

/// Writes text to path atomically: a temporary file in the same folder, flushed, then
/// renamed over the target. On failure the target is untouched and a diagnostic says why.
SOMOD_FORMATS_EXPORT Diagnostics writeFileAtomic(const std::string& path, std::string_view text);
/// Saves an object canonically and atomically.
SOMOD_FORMATS_EXPORT Diagnostics saveObject(const SmartObject& object, const std::string& path);
/// Saves a world canonically and atomically.
SOMOD_FORMATS_EXPORT Diagnostics saveWorld(const WorldSpec& world, const std::string& path);

/// Reads a whole text file within a size limit; on failure returns nullopt and a diagnostic.
SOMOD_FORMATS_EXPORT std::optional<std::string> readTextFile(const std::string& path,
                                                             std::size_t maxBytes,
                                                             Diagnostics& diagnostics);

}  // namespace somod::formats
