// Internal: one connection's session, the protocol's logic without the sockets. It turns
// each request frame into its answer frames, in order, and owns the session's run state.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "somod/runtime/state.h"
#include "worlds.h"

namespace somod::runtime::service::detail {

/// What every session of a server shares.
struct SessionContext {
  WorldCache* worlds = nullptr;
  std::string token;             ///< required in hello when not empty
  std::string serverName;        ///< "somod 0.4.0"
  Json limits = Json::object();  ///< echoed in hello
  int maxTrainViews = 2000;
};

/// The answer to one frame.
struct Reply {
  std::vector<Json> frames;
  bool close = false;  ///< the connection ends after these frames
  std::string error;   ///< "code: message" of an error frame, for the log
  std::string type;    ///< the request's type, for the log
};

/// One connection's protocol state.
class Session {
 public:
  explicit Session(const SessionContext& context) : context_(context) {}
  /// Answers one frame (its text, without the newline).
  Reply handle(const std::string& frame);

 private:
  Json hello(const Json& request, Reply& reply);
  Json declare(const Json& request);
  Json model(const Json& request);
  Json train(const Json& request);
  Json query(const Json& request);
  std::vector<int> agentsOf(const Json& request) const;
  Json installModel(std::shared_ptr<const PerceptionModel> classifier, const std::string& file,
                    const std::vector<int>& agents);

  const SessionContext& context_;
  bool greeted_ = false;
  bool retinaImages_ = false;
  std::shared_ptr<const DeclaredWorld> world_;
  std::vector<std::shared_ptr<Perceiver>> perceivers_;  ///< per agent (model/train replace)
  State state_;
  std::uint64_t seed_ = 1;
  Json lastDiagnostics_ = Json::array();  ///< of the request being answered
};

}  // namespace somod::runtime::service::detail
