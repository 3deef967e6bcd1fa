// The smart object definition: exactly what a .smobj file says, in the eight interaction
// feature classes of the paper's Table 1.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "somod/formats/behaviour.h"
#include "somod/formats/common.h"
#include "somod/formats/export.h"
#include "somod/formats/json_positions.h"

namespace somod::formats {

/// The file format version this library writes.
inline constexpr int kObjectFormatVersion = 2;
/// The value of the root "format" member of an object file.
inline constexpr const char* kObjectFormatName = "somod-object";

/// Descriptions: what the object is, for people and for reasoning modules.
struct Description {
  std::string name;          ///< display name
  std::string className;     ///< semantic class, e.g. "door"; perception classifies to it
  std::string purpose;       ///< what the object is for
  std::string designIntent;  ///< why it is modelled the way it is
  std::string text;          ///< free text
  std::vector<std::string> tags;
  bool perceptible = true;  ///< whether perception is trained to recognise the class
  Json extra = Json::object();

  SOMOD_FORMATS_EXPORT bool operator==(const Description& o) const;
};

/// The inline primitive shapes; all are centred on the part origin, axis along z.
enum class PrimitiveKind { Box, Sphere, Cylinder, Cone, Prism };

/// "box", "sphere", "cylinder", "cone" or "prism".
SOMOD_FORMATS_EXPORT const char* primitiveName(PrimitiveKind kind);
/// Parses a primitive name.
SOMOD_FORMATS_EXPORT std::optional<PrimitiveKind> parsePrimitive(std::string_view text);

/// A part's shape: an inline primitive or a node of a mesh file.
struct Geometry {
  enum class Kind { Primitive, Mesh };
  Kind kind = Kind::Primitive;
  PrimitiveKind primitive = PrimitiveKind::Box;
  Vec3 size = Vec3(0.1, 0.1, 0.1);  ///< box: edge lengths along x, y, z (metres)
  double radius = 0.05;             ///< sphere, cylinder, cone; prism circumradius (metres)
  double height = 0.1;              ///< cylinder, cone, prism: extent along z (metres)
  int sides = 3;                    ///< prism: number of sides of the base polygon, >= 3
  std::string mesh;                 ///< mesh file, relative to the object file
  std::string node;                 ///< node inside the mesh file; empty for the whole file
  Json extra = Json::object();

  SOMOD_FORMATS_EXPORT bool operator==(const Geometry& o) const;
};

/// Parts: named pieces of the object.
struct Part {
  std::string name;
  Geometry geometry;
  Transform transform;               ///< placement in the parent part (or the object) frame
  std::string parent;                ///< parent part; empty for the object root
  double mass = 0.0;                 ///< kilograms, >= 0
  std::optional<Vec3> centerOfMass;  ///< metres, in the part frame; default: its origin
  Material material;
  Json extra = Json::object();

  SOMOD_FORMATS_EXPORT bool operator==(const Part& o) const;
};

/// How an action moves its part.
enum class ActionType { Translation, Rotation };

/// "translation" or "rotation", as in the file.
SOMOD_FORMATS_EXPORT const char* actionTypeName(ActionType type);
/// Parses an action type name.
SOMOD_FORMATS_EXPORT std::optional<ActionType> parseActionType(std::string_view text);

/// Actions: one degree of freedom of one part.
struct Action {
  std::string name;
  std::string part;
  ActionType type = ActionType::Rotation;
  Vec3 axis = Vec3::UnitZ();  ///< unit direction in the part's parent frame
  Vec3 pivot = Vec3::Zero();  ///< rotation: a point on the axis, parent frame (metres)
  double min = 0.0;           ///< lower limit: metres or radians
  double max = 0.0;           ///< upper limit: metres or radians
  double initial = 0.0;       ///< starting value, in [min, max]
  double speed = 1.0;         ///< default speed: m/s or rad/s, > 0
  Json extra = Json::object();

  SOMOD_FORMATS_EXPORT bool operator==(const Action& o) const;
};

/// A named parameter of a command (a target value chosen by the caller).
struct CommandParameter {
  std::string name;
  double min = 0.0;           ///< smallest allowed value (unit of the moved action)
  double max = 0.0;           ///< largest allowed value
  double defaultValue = 0.0;  ///< used when the caller gives none
  Json extra = Json::object();

  SOMOD_FORMATS_EXPORT bool operator==(const CommandParameter& o) const;
};

/// One action moved by a command to a fixed target or to a parameter's value.
struct CommandMove {
  std::string action;
  std::optional<double> to;     ///< target value (metres or radians), or
  std::string toParameter;      ///< the parameter giving the target
  std::optional<double> speed;  ///< overrides the action's speed
  Json extra = Json::object();

  SOMOD_FORMATS_EXPORT bool operator==(const CommandMove& o) const;
};

/// Commands: named, parameterised uses of actions; all moves play together.
struct Command {
  std::string name;
  std::string description;
  std::vector<CommandParameter> parameters;
  std::vector<CommandMove> moves;
  Json extra = Json::object();

  SOMOD_FORMATS_EXPORT bool operator==(const Command& o) const;
};

/// Positions: where an agent stands to interact.
struct Position {
  std::string name;
  Transform transform;            ///< agent base pose; the agent faces its local +x
  Vec3 approach = Vec3::UnitX();  ///< direction of the last stretch of walking, object frame
  int capacity = 1;               ///< agents that may stand here at once, >= 1
  std::string part;               ///< moves with this part (e.g. a lift cabin); may be empty
  Json extra = Json::object();

  SOMOD_FORMATS_EXPORT bool operator==(const Position& o) const;
};

/// A hand posture: a named posture from the gesture library, or explicit joint angles.
struct Posture {
  std::string name;            ///< library name, e.g. "power_sphere"
  std::vector<double> joints;  ///< radians, in the order of docs/format.md (16 values)

  bool operator==(const Posture& o) const { return name == o.name && joints == o.joints; }
};

/// Gestures: how a hand takes hold of the object.
struct Gesture {
  std::string name;
  Hand hand = Hand::Any;
  Posture posture;
  std::string part;                ///< the part holding the grasp site
  Vec3 site = Vec3::Zero();        ///< grasp site in the part frame (metres)
  Vec3 approach = -Vec3::UnitZ();  ///< direction the hand moves in to reach the site, part frame
  Json extra = Json::object();

  SOMOD_FORMATS_EXPORT bool operator==(const Gesture& o) const;
};

/// Variables: typed state with an initial value.
struct Variable {
  std::string name;
  VarType type = VarType::Bool;
  Value initial = false;
  std::optional<double> min;        ///< int, float: smallest allowed value
  std::optional<double> max;        ///< int, float: largest allowed value
  std::vector<std::string> values;  ///< enum: the domain
  std::string description;
  Json extra = Json::object();

  SOMOD_FORMATS_EXPORT bool operator==(const Variable& o) const;
};

/// Where an object was read from, for diagnostics.
struct SourceInfo {
  std::string path;                        ///< as given to the reader
  std::shared_ptr<const SourceText> text;  ///< the text it was read from; null when built in memory
};

/// A smart object: its eight interaction feature classes plus unknown root members.
struct SmartObject {
  int version = kObjectFormatVersion;  ///< always the current version after migration
  Description description;
  std::vector<Part> parts;
  std::vector<Action> actions;
  std::vector<Command> commands;
  std::vector<Position> positions;
  std::vector<Gesture> gestures;
  std::vector<Variable> variables;
  std::vector<Behaviour> behaviours;
  Json extra = Json::object();
  SourceInfo source;  ///< not part of equality

  /// Equality of content (source ignored).
  SOMOD_FORMATS_EXPORT bool operator==(const SmartObject& o) const;
  bool operator!=(const SmartObject& o) const { return !(*this == o); }

  /// Lookups by name; null when absent.
  SOMOD_FORMATS_EXPORT const Part* findPart(std::string_view name) const;
  SOMOD_FORMATS_EXPORT const Action* findAction(std::string_view name) const;
  SOMOD_FORMATS_EXPORT const Command* findCommand(std::string_view name) const;
  SOMOD_FORMATS_EXPORT const Position* findPosition(std::string_view name) const;
  SOMOD_FORMATS_EXPORT const Gesture* findGesture(std::string_view name) const;
  SOMOD_FORMATS_EXPORT const Variable* findVariable(std::string_view name) const;
  SOMOD_FORMATS_EXPORT const Behaviour* findBehaviour(std::string_view name) const;
};

}  // namespace somod::formats
