// A client of the perception service (docs/protocol.md), for somod run and other programs:
// a blocking connection with timeouts, and a Perceiver that asks the service.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "somod/runtime/export.h"
#include "somod/runtime/perceiver.h"
#include "somod/runtime/service/protocol.h"

namespace somod::runtime::service {

/// Where a service is: "tcp://HOST:PORT" (or "HOST:PORT"), parsed.
struct Endpoint {
  std::string host = "127.0.0.1";
  unsigned short port = kDefaultPort;
  /// Parses a URL; throws ServiceError("bad-url") saying what is wrong.
  SOMOD_RUNTIME_EXPORT static Endpoint parse(const std::string& url);
  std::string str() const { return host + ":" + std::to_string(port); }
};

/// How a client connects and waits.
struct ClientOptions {
  std::string token;  ///< sent in hello when not empty
  std::vector<std::string> capabilities = {"retina-images"};
  double connectTimeout = 5.0;  ///< seconds
  double replyTimeout = 60.0;   ///< seconds to wait for one answer
  std::string name = "somod";   ///< client name in hello
};

/// One connection to a perception service. Every call blocks until its answer comes and
/// throws ServiceError: the server's error (its code and message), or "timeout",
/// "connection-lost", "connect-failed". Not thread-safe: one caller at a time.
class SOMOD_RUNTIME_EXPORT Client {
 public:
  Client();
  ~Client();
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;
  /// Connects and says hello; the server's hello answer is kept (hello()).
  void connect(const Endpoint& where, const ClientOptions& options = {});
  /// Whether connected (false after close() or a lost connection).
  bool connected() const;
  /// The server's hello (version, capabilities, limits).
  const Json& hello() const { return hello_; }
  /// Sends one request and returns its answer frame, whatever its type (an error frame
  /// included): the raw protocol, for tools and tests.
  Json request(const Json& frame);
  /// request(), throwing ServiceError when the answer is an error frame.
  Json call(const Json& frame);
  /// Declares a world file as the server sees it; "perceiver" overrides every agent's when
  /// not empty. Returns the `declared` answer.
  Json declareFile(const std::string& path, const std::string& perceiver = {});
  /// Declares a world by definition: its JSON and the files it names (relative path to the
  /// file's JSON, or to its text as a JSON string).
  Json declareDefinition(const Json& world, const Json& files, const std::string& perceiver = {});
  /// One look.
  Answer query(const Query& q);
  /// Says goodbye and closes.
  void goodbye();
  /// Closes without goodbye.
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Json hello_;
  std::int64_t seq_ = 0;
};

/// A world file as a `declare` by definition: {"definition": world JSON, "files": the object
/// and mission files it names, by the path it names them with}. Meshes are not included.
/// Throws ServiceError("declare-failed") when a file cannot be read.
SOMOD_RUNTIME_EXPORT Json worldDefinition(const std::string& worldFile);

/// Perception by a remote service: each agent's look is a query with the agent's pose, its
/// near objects, the objects that moved since the last query and its memory when it differs
/// from the last answer. The answer is what the in-process perceiver gives, as long as the
/// rng step() passes is Rng::stream(state.seed, state.tick, agent), which the server remakes.
/// A failure does not throw (perceive() runs inside step()): the agent perceives nothing and
/// failed() tells why.
class SOMOD_RUNTIME_EXPORT RemotePerceiver : public Perceiver {
 public:
  /// Takes a connected client, declares the world file (by its absolute path, or by
  /// definition for a server on another machine) and checks that the server sees the same
  /// objects and agents as `model`. Throws ServiceError.
  RemotePerceiver(std::unique_ptr<Client> client, const Model& model, const std::string& worldFile,
                  const std::string& perceiver = {}, bool byDefinition = false);
  ~RemotePerceiver() override;
  std::string name() const override { return "remote"; }
  void perceive(const Model& model, const State& state, int agent, Rng& rng,
                std::vector<Percept>& out) override;
  /// Why the last look failed, or empty.
  std::string failure() const;
  /// The server's `declared` answer.
  const Json& declared() const { return declared_; }

 private:
  std::unique_ptr<Client> client_;
  Json declared_;
  mutable std::mutex mutex_;
  std::string failure_;
  std::vector<InstanceUpdate> sent_;            ///< object states as the server has them
  std::vector<std::vector<Percept>> answered_;  ///< per agent, the last answer
};

}  // namespace somod::runtime::service
