// The perception service protocol (docs/protocol.md): versions, limits, error codes, and the
// query and answer of one look in C++ form, with their JSON encodings.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "somod/formats/common.h"
#include "somod/runtime/export.h"
#include "somod/runtime/retina.h"
#include "somod/runtime/state.h"

namespace somod::runtime::service {

using formats::Json;

/// The protocol version this build speaks (docs/protocol.md is version 1).
inline constexpr int kProtocolVersion = 1;
/// The default TCP port of `somod serve`.
inline constexpr unsigned short kDefaultPort = 7878;
/// Default largest client-to-server frame, bytes (newline excluded).
inline constexpr std::size_t kDefaultMaxFrame = 1u << 20;
/// Largest server-to-client frame, bytes (retina images make answers large).
inline constexpr std::size_t kMaxAnswerFrame = 16u << 20;

/// A failed request or a broken connection: the protocol's error code and a message.
class SOMOD_RUNTIME_EXPORT ServiceError : public std::runtime_error {
 public:
  ServiceError(std::string code, const std::string& message)
      : std::runtime_error(message), code_(std::move(code)) {}
  /// "timeout", "connection-lost", "not-declared", ... (docs/protocol.md, Errors).
  const std::string& code() const { return code_; }

 private:
  std::string code_;
};

/// Where an agent is and where it looks (the paper's position and viewing direction).
struct AgentPose {
  double x = 0, y = 0, z = 0;              ///< base position, metres, world
  double yaw = 0;                          ///< radians
  double pan = 0, tilt = 0, vergence = 0;  ///< head and eyes, radians
};

/// The state of one object that moves: action values and the parts taken out of the
/// kinematics (their world pose), as State::instances holds them.
struct InstanceUpdate {
  int id = -1;
  std::vector<double> actions;
  std::vector<std::optional<Iso3>> placed;  ///< per part
};

/// One look of one agent (the `query` request).
struct Query {
  int agent = 0;
  std::int64_t tick = 0;
  double time = 0.0;                  ///< seconds
  std::optional<std::uint64_t> seed;  ///< noise stream seed; the session's when unset
  AgentPose pose;
  std::optional<std::vector<int>> near;   ///< object ids nearest first; server's own when unset
  std::vector<InstanceUpdate> instances;  ///< objects changed since the last query
  std::optional<std::vector<Percept>> memory;  ///< the server's last answer when unset
  std::optional<double> fieldOfView;           ///< radians; must be the agent's
  bool retina = false;                         ///< answer with the retina images
};

/// What the agent perceives (the `perceived` answer).
struct Answer {
  int agent = 0;
  std::int64_t tick = 0;
  Vec3 eyePosition = Vec3::Zero();    ///< between the eyes, world metres
  Vec3 eyeDirection = Vec3::UnitX();  ///< unit gaze
  std::vector<Percept> percepts;
  std::optional<RetinaImage> left, right;  ///< when asked for (intensity and depth only)
};

/// A number for JSON: finite values as numbers, others as "inf", "-inf", "nan".
SOMOD_RUNTIME_EXPORT Json number(double v);
/// The inverse of number(); throws ServiceError("bad-message") naming `field`.
SOMOD_RUNTIME_EXPORT double number(const Json& j, const std::string& field);

/// JSON of a percept (docs/protocol.md, `perceived`); classes name class indices.
SOMOD_RUNTIME_EXPORT Json perceptJson(const Percept& p, const std::vector<std::string>& classes);
/// A percept from JSON; throws ServiceError("bad-message").
SOMOD_RUNTIME_EXPORT Percept perceptFromJson(const Json& j);

/// The `query` request of a look.
SOMOD_RUNTIME_EXPORT Json queryJson(const Query& q);
/// A look from a `query` request; throws ServiceError("bad-message").
SOMOD_RUNTIME_EXPORT Query queryFromJson(const Json& j);

/// The `perceived` answer.
SOMOD_RUNTIME_EXPORT Json answerJson(const Answer& a, const std::vector<std::string>& classes);
/// An answer from `perceived`; throws ServiceError("bad-message").
SOMOD_RUNTIME_EXPORT Answer answerFromJson(const Json& j);

/// An `error` frame.
SOMOD_RUNTIME_EXPORT Json errorJson(const std::string& code, const std::string& message,
                                    bool fatal = false, const Json& seq = nullptr);

}  // namespace somod::runtime::service
