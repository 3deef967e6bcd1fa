// The world definition: what a .world.json file says. Object instances placed in the
// world, lights, named places, and agents with their bodies, perception and missions.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "somod/formats/common.h"
#include "somod/formats/export.h"
#include "somod/formats/object.h"

namespace somod::formats {

/// The world file format version this library writes.
inline constexpr int kWorldFormatVersion = 1;
/// The value of the root "format" member of a world file.
inline constexpr const char* kWorldFormatName = "somod-world";

/// A point light.
struct Light {
  Vec3 position = Vec3(0, 0, 3);  ///< metres
  Vec3 color = Vec3(1, 1, 1);     ///< linear RGB in [0, 1]
  double intensity = 1.0;         ///< dimensionless scale, >= 0
  Json extra = Json::object();
  SOMOD_FORMATS_EXPORT bool operator==(const Light& o) const;
};

/// A named place in the world that missions can go to.
struct Place {
  std::string name;
  Vec3 position = Vec3::Zero();  ///< metres (z ignored for walking)
  double heading = 0.0;          ///< radians about z
  Json extra = Json::object();
  SOMOD_FORMATS_EXPORT bool operator==(const Place& o) const;
};

/// One smart object placed in the world.
struct ObjectInstance {
  std::string name;  ///< unique in the world
  std::string file;  ///< .smobj path, relative to the world file
  Transform pose;    ///< object frame in the world
  std::vector<std::pair<std::string, Value>> variables;  ///< initial value overrides
  Json extra = Json::object();
  SOMOD_FORMATS_EXPORT bool operator==(const ObjectInstance& o) const;
};

/// How an agent perceives.
struct PerceptionSettings {
  std::string perceiver = "retina";  ///< "retina" (simulated eyes) or "oracle" (true world)
  std::string retina = "1d";         ///< "1d" strip or "2d" image
  int width = 128;                   ///< pixels per retina row
  int height = 1;                    ///< rows (1 for a 1D strip)
  double fieldOfView = 1.0;          ///< horizontal, radians
  double noise = 0.02;               ///< standard deviation of retina intensity noise
  double range = 6.0;                ///< attention radius, metres
  std::string model;                 ///< trained classifier file; empty for the default
  double confidence = 0.6;           ///< below this a classification is "unknown"
  double odometryNoise = 0.0;        ///< standard deviation, metres per metre walked
  double memory = 2.5;               ///< seconds a percept not seen again is remembered
  double refresh = 1.0;              ///< seconds after which a known region is classified again
  /// Seconds after a look that recognised a region during which the agent makes no saccade
  /// (whole ticks); 0: one may come every tick (docs/perception.md, "Pacing").
  double saccadeInterval = 0.0;
  Json extra = Json::object();
  SOMOD_FORMATS_EXPORT bool operator==(const PerceptionSettings& o) const;
};

/// One agent: its body, where it starts, how it perceives and what it is after.
struct AgentSpec {
  std::string name;
  Json body = "humanoid";  ///< as written: a preset name, or {"preset": ...} plus overrides
  Transform pose;          ///< base pose on the floor (z and roll/pitch are ignored)
  PerceptionSettings perception;
  std::string mission;  ///< .mission path, relative to the world file
  Json extra = Json::object();
  SOMOD_FORMATS_EXPORT bool operator==(const AgentSpec& o) const;
};

/// A world.
struct WorldSpec {
  int version = kWorldFormatVersion;
  std::string name;
  double timeStep = 0.02;  ///< seconds per tick, > 0
  std::uint64_t seed = 1;  ///< default seed of the run's random generator
  double ambient = 0.2;    ///< ambient light level in [0, 1]
  /// Saccades all retina agents together may make in one tick; 0: no limit
  /// (docs/perception.md, "Pacing").
  int saccadesPerTick = 0;
  std::vector<Light> lights;
  std::vector<Place> places;
  std::vector<ObjectInstance> objects;
  std::vector<AgentSpec> agents;
  Json extra = Json::object();
  SourceInfo source;

  /// Equality of content (source ignored).
  SOMOD_FORMATS_EXPORT bool operator==(const WorldSpec& o) const;
  bool operator!=(const WorldSpec& o) const { return !(*this == o); }
};

}  // namespace somod::formats
