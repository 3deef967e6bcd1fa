// Internal: one client connection of the server. Its I/O runs on the server's network thread
// (asynchronous, never blocking); its requests run in order on a strand of the perception
// pool; frames, queued requests and unsent answers are bounded, and two timeouts cut off
// clients that stall.
#pragma once

#include <array>
#include <asio.hpp>
#include <atomic>
#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "session.h"
#include "somod/runtime/service/server.h"

namespace somod::runtime::service::detail {

using Clock = std::chrono::steady_clock;

/// What the server's connections share (owned by the server, read-only while serving).
struct ServerShared {
  asio::io_context& io;
  asio::thread_pool& pool;
  const ServerOptions& options;
  SessionContext context;
  std::function<void(ServerOptions::Log, const std::string&)> log;
  std::function<void(int)> closed;  ///< called on the network thread with the connection id
};

class Connection : public std::enable_shared_from_this<Connection> {
 public:
  Connection(asio::ip::tcp::socket socket, ServerShared& shared, int id);
  /// Starts reading (network thread).
  void start();
  /// Sends a fatal error instead of serving (too many clients), then closes.
  void reject(const std::string& code, const std::string& message);
  /// Graceful stop: no more requests; goodbye once the ones in flight are answered.
  void stop();
  /// Closes at once.
  void abort(const std::string& why);

 private:
  void read();
  void onRead(const asio::error_code& ec, std::size_t n);
  void dispatch(std::string frame);
  void finished(const Reply& reply);
  void send(const Json& frame);
  void writeNext();
  void closeAfterWrites();
  void arm();
  void onTimer();
  void fatal(const std::string& code, const std::string& message);
  void close(const std::string& why);
  std::string who() const;

  asio::ip::tcp::socket socket_;
  ServerShared& shared_;
  const int id_;
  std::string peer_;
  asio::strand<asio::thread_pool::executor_type> work_;
  asio::steady_timer timer_;
  std::array<char, 16384> buffer_{};
  std::string partial_;                     ///< the frame being received
  std::optional<Clock::time_point> since_;  ///< when its first byte came
  Clock::time_point lastActivity_;
  Clock::time_point opened_;
  std::deque<std::string> out_;  ///< answers not yet sent
  bool writing_ = false;
  bool reading_ = true;  ///< false once the peer ended or we stopped listening to it
  bool closeWhenSent_ = false;
  bool stopping_ = false;
  /// Set on the network thread, also read on the pool: requests still queued for a
  /// connection that has gone are skipped, so its backlog does not delay other clients.
  std::atomic<bool> closed_{false};
  int inFlight_ = 0;
  long requests_ = 0;
  std::string closeReason_ = "closed";
  Session session_;  ///< used only on work_
};

}  // namespace somod::runtime::service::detail
