// The perception service (`somod serve`): many clients over TCP, each with its own session,
// perception on a thread pool, per-connection limits and a graceful shutdown.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "somod/runtime/export.h"
#include "somod/runtime/service/protocol.h"

namespace somod::runtime::service {

/// How a server listens and what it allows (docs/protocol.md, Limits and timeouts).
struct ServerOptions {
  std::string host = "127.0.0.1";      ///< address to listen on; not loopback needs a token
  unsigned short port = kDefaultPort;  ///< 0: any free port (see Server::port())
  std::string modelFile;               ///< classifier for every retina agent; empty: theirs
  std::string token;                   ///< required in hello when not empty
  int threads = 0;                     ///< perception threads; 0: the number of cores
  int maxClients = 64;
  std::size_t maxFrame = kDefaultMaxFrame;  ///< bytes, client to server
  int maxQueued = 8;                        ///< requests waiting per connection
  int maxPendingAnswers = 64;               ///< frames unsent per connection before closing it
  double idleTimeout = 300.0;               ///< seconds without a request
  double readTimeout = 10.0;                ///< seconds from a frame's first byte to its end
  double shutdownTimeout = 30.0;            ///< seconds in-flight requests get to finish
  enum class Log { Quiet, Normal, Verbose } log = Log::Normal;
  /// Where log lines go (default: stderr).
  std::function<void(const std::string&)> logSink;
};

/// A perception server. listen(), then run() until stop() (or a signal) drains it.
class SOMOD_RUNTIME_EXPORT Server {
 public:
  explicit Server(ServerOptions options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;
  /// Loads the model, binds and listens; throws ServiceError("listen-failed") with the reason.
  void listen();
  /// The port listened on (the one chosen when options.port was 0).
  unsigned short port() const;
  /// Serves until stopped; returns once every connection is closed.
  void run();
  /// Stops gracefully: no new connections or requests; in-flight requests are answered, then
  /// every client gets goodbye. Thread-safe.
  void stop();
  /// What a SIGINT or SIGTERM asks of a running server (`somod serve` takes them in a thread
  /// of its own and calls this): the first is stop(), a later one closes every connection at
  /// once. Thread-safe, and safe from any thread but a signal handler.
  void signalled(int signal);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Whether a host string is a loopback address ("127.x.x.x", "::1", "localhost").
SOMOD_RUNTIME_EXPORT bool isLoopback(const std::string& host);

}  // namespace somod::runtime::service
