// Small value types shared by every definition: vectors, transforms, values, hands.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "somod/formats/export.h"

namespace somod::formats {

using Vec3 = Eigen::Vector3d;
using Json = nlohmann::json;

/// A rigid placement: translation (metres) then rotation as fixed-axis roll, pitch, yaw
/// (radians, applied about x, then y, then z: the URDF convention). Right-handed, z up.
struct Transform {
  Vec3 translation = Vec3::Zero();  ///< metres
  Vec3 rpy = Vec3::Zero();          ///< radians (roll about x, pitch about y, yaw about z)
  Json extra = Json::object();      ///< unknown members, kept through load/save

  /// The transform as an isometry (rotation = Rz(yaw) * Ry(pitch) * Rx(roll)).
  SOMOD_FORMATS_EXPORT Eigen::Isometry3d isometry() const;
  /// True when translation and rotation are exactly zero.
  bool isIdentity() const { return translation.isZero(0) && rpy.isZero(0) && extra.empty(); }
  bool operator==(const Transform& o) const {
    return translation == o.translation && rpy == o.rpy && extra == o.extra;
  }
  bool operator!=(const Transform& o) const { return !(*this == o); }
};

/// Phong surface parameters; perception shades retina pixels with them.
struct Material {
  Vec3 color = Vec3(0.7, 0.7, 0.7);  ///< linear RGB, each in [0, 1]
  double ambient = 0.1;              ///< ka, dimensionless in [0, 1]
  double diffuse = 0.7;              ///< kd, dimensionless in [0, 1]
  double specular = 0.2;             ///< ks, dimensionless in [0, 1]
  double shininess = 16.0;           ///< Phong exponent, >= 1
  Json extra = Json::object();       ///< unknown members, kept through load/save

  bool operator==(const Material& o) const {
    return color == o.color && ambient == o.ambient && diffuse == o.diffuse &&
           specular == o.specular && shininess == o.shininess && extra == o.extra;
  }
};

/// Which hand a gesture or instruction uses.
enum class Hand { Any, Left, Right };

/// "any", "left" or "right".
SOMOD_FORMATS_EXPORT const char* handName(Hand hand);
/// Parses "any", "left" or "right".
SOMOD_FORMATS_EXPORT std::optional<Hand> parseHand(std::string_view text);

/// The type of a state variable.
enum class VarType { Bool, Int, Float, String, Enum };

/// "bool", "int", "float", "string" or "enum".
SOMOD_FORMATS_EXPORT const char* varTypeName(VarType type);
/// Parses a variable type name.
SOMOD_FORMATS_EXPORT std::optional<VarType> parseVarType(std::string_view text);

/// A literal value: bool, integer, real, or string (enum values are strings).
using Value = std::variant<bool, std::int64_t, double, std::string>;

/// The value as it is written in the textual syntax (strings quoted, reals with a point).
SOMOD_FORMATS_EXPORT std::string valueToText(const Value& value);
/// The value as JSON.
SOMOD_FORMATS_EXPORT Json valueToJson(const Value& value);
/// A JSON scalar as a value; nullopt for arrays, objects, null and non-finite numbers.
SOMOD_FORMATS_EXPORT std::optional<Value> valueFromJson(const Json& json);
/// A short name of the value's kind, for messages: "bool", "integer", "number", "string".
SOMOD_FORMATS_EXPORT const char* valueKindName(const Value& value);
/// Shortest text that reads back as the same double, always with a '.' or exponent.
SOMOD_FORMATS_EXPORT std::string formatReal(double value);

/// True when the name can be written in the textual syntax: [A-Za-z_][A-Za-z0-9_]*.
SOMOD_FORMATS_EXPORT bool isIdentifier(std::string_view name);

}  // namespace somod::formats
