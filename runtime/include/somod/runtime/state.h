// The run state: everything that changes while a world runs. One State per run, advanced by
// step(const Model&, State&, ...). Deterministic for a given model and seed.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "somod/runtime/export.h"
#include "somod/runtime/model.h"

namespace somod::runtime {

/// What an agent perceives of one object (the paper's section 6.2 answer).
struct Percept {
  int classIndex = -1;           ///< index into Model::classes; -1 unknown
  int instance = -1;             ///< the smart object instance it maps to; -1 none
  int part = -1;                 ///< the part of the instance seen, -1 for the whole object
  bool whole = true;             ///< whole object, or a primitive seen as part of a larger shape
  Vec3 position = Vec3::Zero();  ///< world, metres
  /// Estimated position error, metres: one standard deviation along the worst direction
  /// (the square root of the covariance's largest eigenvalue).
  double error = 0.0;
  /// The position's covariance, world, square metres (perception.md, "The visual memory").
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  double distance = 0.0;    ///< from the eyes, metres
  double confidence = 1.0;  ///< in [0, 1]
  /// The looks' class evidence fused, one natural log per class of Model::classes relative to
  /// the best (0 for it, never below -9): the class and confidence are its best and that
  /// one's softmax. Empty where perception gives none (the oracle). perception.md, "Class
  /// evidence fused over looks".
  std::vector<double> evidence;
  double seenAt = 0.0;        ///< when the eyes last saw it, seconds
  double classifiedAt = 0.0;  ///< when it was last classified, seconds
};

/// One arm's joints, fingers, and what it is doing.
struct ArmState {
  enum class Mode { Idle, Resting, Reaching, Holding };
  std::vector<double> joints;  ///< radians
  Posture fingers{};           ///< radians
  Posture fingerTarget{};      ///< radians
  Mode mode = Mode::Idle;
  int gripInstance = -1;  ///< gesture's instance while reaching or holding
  int gripGesture = -1;
  int phase = 0;              ///< reaching: 0 toward the pre-grasp point, 1 along the approach
  double stalled = 0.0;       ///< seconds without progress
  double bestError = 1e9;     ///< metres
  int attachedInstance = -1;  ///< the part that follows the hand
  int attachedPart = -1;
  Iso3 attachOffset = Iso3::Identity();  ///< part pose in the palm frame
  bool done = true;                      ///< the current motion has completed
  std::string failure;                   ///< why the last reach failed
};

/// A walk in progress.
struct WalkState {
  bool active = false;
  bool arrived = false;
  Vec3 goal = Vec3::Zero();       ///< world x, y
  std::optional<double> goalYaw;  ///< radians
  Vec3 approach = Vec3::Zero();   ///< unit, world; zero when none
  std::vector<Vec3> path;         ///< waypoints (x, y)
  std::size_t next = 0;
  double stalled = 0.0;  ///< seconds
  double best = 1e9;     ///< closest distance to the goal so far, metres
  int replans = 0;
  std::string failure;      ///< set when stuck or no path
  int ignoreInstance = -1;  ///< instance whose parts do not block (standing on it)
  bool replan = false;      ///< asks the (sequential) reasoning phase for a new path
};

/// A behaviour being run by one agent.
struct RunState {
  struct Frame {
    int behaviour = -1;
    int ip = 0;
  };
  bool active = false;
  int instance = -1;
  int behaviour = -1;  ///< the behaviour claimed (the bottom of the stack)
  std::vector<Frame> stack;
  bool begun = false;            ///< the current instruction has started
  double started = 0.0;          ///< when it started, seconds
  int waitingPlay = -1;          ///< play id being waited for
  std::vector<int> nowaitPlays;  ///< play ids started without waiting
  int hand = -1;                 ///< arm of the last gesture
  int positionInstance = -1;     ///< claimed position
  int position = -1;
  int slot = -1;
  int history = -1;     ///< index into the instance's history
  std::string refusal;  ///< last reason a position was refused (reported once)
  std::string outcome;  ///< of the last finished run: completed, failed, preempted
  std::string reason;   ///< why it failed
};

/// A mission in progress.
struct MissionState {
  enum class Status { Idle, Running, Completed, Failed };
  Status status = Status::Idle;
  int task = 0;
  int step = 0;
  bool stepBegun = false;
  double stepStart = 0.0;          ///< seconds
  int target = -1;                 ///< instance found by the task's last Find
  std::vector<int> taskDone;       ///< per task: 0 pending, 1 completed, 2 abandoned
  std::vector<int> taskRuns;       ///< per task: times it has completed so far (repeat)
  int suspended = -1;              ///< task to resume after a preemption
  double searchClock = 0.0;        ///< seconds spent searching
  double searchHeading = 0.0;      ///< radians: where the search sweep began
  int searchMoves = 0;             ///< walks of this search to look again from elsewhere
  int searchTurns = 0;             ///< full turns of the sweep the search has moved on after
  Vec3 searchFrom = Vec3::Zero();  ///< where the search began (x, y), metres
  Vec3 searchAway = Vec3::Zero();  ///< unit: away from what was nearest when it began
  int closerLooks = 0;             ///< walks of this search nearer to something unknown
  bool goingCloser = false;        ///< one of them is under way
  Vec3 closerAt = Vec3::Zero();    ///< where the unknown thing of the last one is, metres
  std::string lastRefusal;
  std::string failure;
};

/// One agent.
struct AgentState {
  double x = 0, y = 0, z = 0;              ///< base position, metres (z: the floor it stands on)
  double yaw = 0;                          ///< radians
  double pan = 0, tilt = 0, vergence = 0;  ///< head and eyes, radians
  Vec3 gazeTarget = Vec3::Zero();          ///< world point the eyes go to
  bool gazeActive = false;
  bool gazeOnTarget = false;
  std::vector<ArmState> arms;
  WalkState walk;
  std::vector<std::pair<int, double>> near;  ///< instances within range, nearest first, metres
  std::vector<Percept> percepts;
  RunState run;
  MissionState mission;
  bool contact = false;          ///< haptics: a hand touches or holds something
  double heldMass = 0.0;         ///< kilograms in the hands
  Vec3 odometry = Vec3::Zero();  ///< estimated x, y, yaw (drifts with odometry noise)
  int standingInstance = -1;     ///< standing on a position that moves with a part
  int standingPosition = -1;
  int standingSlot = -1;
  std::vector<std::string> notes;  ///< messages from parallel phases, emitted after them
};

/// A command being played on an instance.
struct Play {
  int id = 0;
  int command = -1;
  int agent = -1;                               ///< who started it; -1 the object itself
  std::vector<std::pair<int, double>> targets;  ///< action, target value
  std::vector<double> speeds;                   ///< per target, m/s or rad/s
  bool done = false;
};

/// One interaction of an agent with an instance, as the paper's objects keep it.
struct HistoryEntry {
  int agent = -1;
  int behaviour = -1;
  std::int64_t startTick = 0;
  std::int64_t endTick = -1;  ///< -1 while running
  std::string outcome;        ///< "running", "completed", "failed", "preempted"
  std::string reason;
};

/// One object instance.
struct InstanceState {
  std::vector<Value> variables;
  std::vector<double> actions;   ///< current value of each action
  std::vector<int> actionOwner;  ///< play id driving each action, -1 none
  std::vector<Play> plays;
  std::vector<Iso3> partWorld;  ///< world pose of each part
  std::vector<std::optional<Iso3>>
      placed;  ///< parts taken out of the kinematics (attached, then released), world
  std::vector<std::vector<int>> behaviourUsers;  ///< agents running each behaviour
  std::vector<std::vector<int>> positionSlots;   ///< agent in each slot of each position, -1 free
  std::vector<HistoryEntry> history;
  Aabb bounds;          ///< world
  bool changed = true;  ///< something moved or was set this tick
};

/// Something worth a line in `somod run`'s output.
struct Event {
  std::int64_t tick = 0;
  double time = 0.0;  ///< seconds
  int agent = -1;
  std::string kind;  ///< e.g. "task-started", "object-found", "claim-refused"
  std::string message;
};

/// The whole run state.
struct State {
  std::int64_t tick = 0;
  double time = 0.0;  ///< seconds
  std::uint64_t seed = 1;
  std::vector<InstanceState> instances;
  std::vector<AgentState> agents;
  std::vector<Event> events;  ///< events of the last tick
  int nextPlayId = 1;
};

/// A fresh state for a model: initial variables, actions, poses; seed 0 means the world's.
SOMOD_RUNTIME_EXPORT State makeState(const Model& model, std::uint64_t seed = 0);

}  // namespace somod::runtime
