// The compiled model: built once from a world's definitions, immutable, read through
// `const Model&` everywhere. Names are resolved to indices, geometry is imported or
// tessellated, bodies and missions are compiled.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "somod/formats/behaviour.h"
#include "somod/formats/body.h"
#include "somod/formats/mission.h"
#include "somod/formats/object.h"
#include "somod/formats/world.h"
#include "somod/runtime/export.h"
#include "somod/runtime/geometry.h"

namespace somod::runtime {

using formats::Hand;
using formats::Value;
using Iso3 = Eigen::Isometry3d;

/// Number of finger joint angles in a hand posture.
inline constexpr int kFingerJoints = 16;
using Posture = std::array<double, kFingerJoints>;  ///< radians

/// A condition with variables resolved to indices of the object's variables.
struct CondModel {
  formats::Condition::Kind kind = formats::Condition::Kind::Compare;
  int variable = -1;
  formats::CompareOp op = formats::CompareOp::Eq;
  Value value = false;
  std::vector<CondModel> operands;
};

/// An instruction with its target resolved. target indexes the list its op refers to
/// (variables, commands, behaviours, positions, gestures or parts); for Look, lookAtPart
/// says which.
struct InstrModel {
  formats::Op op = formats::Op::Comment;
  int target = -1;
  bool lookAtPart = false;
  std::optional<CondModel> condition;
  std::string conditionText;      ///< the condition as written, for messages
  std::optional<double> timeout;  ///< seconds
  formats::SetMode mode = formats::SetMode::Assign;
  Value value = false;
  std::vector<std::pair<int, double>> arguments;  ///< parameter index, value
  bool wait = true;
  double seconds = 0.0;
  Hand hand = Hand::Any;
};

struct BehaviourModel {
  std::string name;
  int capacity = 1;
  std::optional<CondModel> precondition;
  std::string preconditionText;  ///< as written, for messages
  std::vector<InstrModel> instructions;
};

struct PartModel {
  std::string name;
  int parent = -1;                   ///< index of the parent part, -1 for a root part
  Iso3 rest = Iso3::Identity();      ///< placement in the parent (or object) frame
  std::shared_ptr<const Mesh> mesh;  ///< in the part frame
  Aabb bounds;                       ///< of the mesh, part frame
  double mass = 0.0;                 ///< kilograms
  Vec3 centerOfMass = Vec3::Zero();  ///< part frame, metres
  formats::Material material;
  std::vector<int> actions;  ///< actions that move this part
  std::vector<int> children;
};

struct ActionModel {
  std::string name;
  int part = -1;
  formats::ActionType type = formats::ActionType::Rotation;
  Vec3 axis = Vec3::UnitZ();             ///< unit, parent frame
  Vec3 pivot = Vec3::Zero();             ///< metres, parent frame
  double min = 0, max = 0, initial = 0;  ///< metres or radians
  double speed = 1.0;                    ///< m/s or rad/s
};

struct MoveModel {
  int action = -1;
  double to = 0.0;     ///< fixed target, used when parameter < 0
  int parameter = -1;  ///< index into the command's parameters
  double speed = 1.0;
};

struct CommandModel {
  std::string name;
  std::vector<formats::CommandParameter> parameters;
  std::vector<MoveModel> moves;
};

struct PositionModel {
  std::string name;
  Iso3 pose = Iso3::Identity();   ///< in the object frame, or the part's frame when part >= 0
  Vec3 approach = Vec3::UnitX();  ///< unit, same frame
  int capacity = 1;
  int part = -1;
};

struct GestureModel {
  std::string name;
  Hand hand = Hand::Any;
  Posture posture{};
  int part = -1;
  Vec3 site = Vec3::Zero();        ///< part frame, metres
  Vec3 approach = -Vec3::UnitZ();  ///< unit, part frame
};

/// One smart object, compiled (shared by all its instances).
struct SOMOD_RUNTIME_EXPORT ObjectModel {
  std::string file;
  std::shared_ptr<const formats::SmartObject> definition;
  std::string className;
  int classIndex = -1;  ///< index into Model::classes
  bool perceptible = true;
  std::vector<PartModel> parts;  ///< parents before children
  std::vector<ActionModel> actions;
  std::vector<CommandModel> commands;
  std::vector<PositionModel> positions;
  std::vector<GestureModel> gestures;
  std::vector<formats::Variable> variables;
  std::vector<BehaviourModel> behaviours;
  Aabb restBounds;  ///< object frame, all parts at rest

  int findBehaviour(const std::string& name) const;
  int findPart(const std::string& name) const;
};

/// One placed object.
struct InstanceModel {
  std::string name;
  int object = -1;
  Iso3 pose = Iso3::Identity();
  std::vector<Value> initialVariables;
};

/// One joint of a compiled arm.
struct JointModel {
  std::string name;
  Vec3 axis = Vec3::UnitZ();   ///< unit, joint frame
  Vec3 offset = Vec3::Zero();  ///< metres
  double min = -M_PI, max = M_PI, speed = 2.0;
};

struct ArmModel {
  Hand side = Hand::Right;
  Vec3 shoulder = Vec3::Zero();  ///< body frame, metres
  std::vector<JointModel> joints;
  Vec3 tool = Vec3::Zero();  ///< palm from the last joint
  std::vector<double> rest;  ///< radians
  double handSpeed = 0.5;    ///< m/s
  double fingerSpeed = 3.0;  ///< rad/s
  double reach = 0.0;        ///< metres from the shoulder to the fully stretched palm
};

struct SOMOD_RUNTIME_EXPORT BodyModel {
  formats::BodySpec spec;
  std::vector<ArmModel> arms;  ///< index 0 left, 1 right when both exist
  int arm(Hand side) const;    ///< index of the arm on that side, -1 if none
};

/// A compiled mission step.
struct StepModel {
  formats::MissionStep::Kind kind = formats::MissionStep::Kind::Wait;
  int classIndex = -1;            ///< Find
  std::string className;          ///< Find
  std::string tag;                ///< Find
  double within = 0.0;            ///< Find: metres
  std::optional<double> timeout;  ///< seconds
  std::string behaviour;          ///< Use
  Vec3 point = Vec3::Zero();      ///< Goto: world x, y
  std::optional<double> heading;  ///< Goto: radians
  std::string place;              ///< Goto by name (for messages)
  double seconds = 0.0;           ///< Wait
};

struct TaskModel {
  std::string name;
  int priority = 0;
  formats::PreemptPolicy onPreempt = formats::PreemptPolicy::Resume;
  int repeat = 1;  ///< runs of the task; formats::kRepeatForever: no end
  std::vector<StepModel> steps;
};

struct AgentModel {
  std::string name;
  BodyModel body;
  Vec3 start = Vec3::Zero();  ///< x, y on the floor
  double startYaw = 0.0;      ///< radians
  formats::PerceptionSettings perception;
  std::string missionName;
  std::vector<TaskModel> tasks;  ///< empty: the agent only stands
};

/// A whole compiled world.
struct SOMOD_RUNTIME_EXPORT Model {
  std::string file;
  std::string name;
  double timeStep = 0.02;  ///< seconds
  std::uint64_t seed = 1;
  double ambient = 0.2;
  int saccadesPerTick = 0;  ///< of all retina agents together in one tick; 0: no limit
  std::vector<formats::Light> lights;
  std::vector<formats::Place> places;
  std::vector<std::string> classes;  ///< sorted class names of the world's objects
  std::vector<ObjectModel> objects;  ///< one per distinct object file
  std::vector<InstanceModel> instances;
  std::vector<AgentModel> agents;
  Aabb bounds;  ///< everything at rest, with agents' starts

  int findInstance(const std::string& name) const;
  /// The object an instance is of.
  const ObjectModel& objectOf(int instance) const {
    return objects[static_cast<std::size_t>(instances[static_cast<std::size_t>(instance)].object)];
  }
  int findAgent(const std::string& name) const;
  int classIndex(const std::string& className) const;
};

}  // namespace somod::runtime
