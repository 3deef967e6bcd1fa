// The server: an acceptor and the connections on one network thread (standalone Asio), the
// perception pool, the shared world cache, signals and the graceful stop.
#include "somod/runtime/service/server.h"

#include <csignal>
#include <iostream>
#include <map>
#include <mutex>
#include <thread>

#include "connection.h"

namespace somod::runtime::service {

bool isLoopback(const std::string& host) {
  if (host == "localhost") return true;
  asio::error_code ec;
  const asio::ip::address a = asio::ip::make_address(host, ec);
  return !ec && a.is_loopback();
}

struct Server::Impl {
  explicit Impl(ServerOptions o)
      : options(std::move(o)),
        pool(static_cast<std::size_t>(options.threads > 0
                                          ? options.threads
                                          : std::max(1u, std::thread::hardware_concurrency()))),
        acceptor(io),
        shutdownTimer(io),
        shared{io, pool, options, {}, {}, {}} {}

  ServerOptions options;
  asio::io_context io;
  asio::thread_pool pool;
  asio::ip::tcp::acceptor acceptor;
  asio::steady_timer shutdownTimer;
  std::unique_ptr<detail::WorldCache> worlds;
  detail::ServerShared shared;
  std::map<int, std::shared_ptr<detail::Connection>> connections;
  int nextId = 1;
  bool stopping = false;
  std::mutex logMutex;

  void log(ServerOptions::Log level, const std::string& text) {
    if (options.log < level) return;
    // Messages may quote what a client sent: printable ASCII only, one line, bounded.
    std::string line = text.substr(0, 400);
    for (char& c : line)
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
    std::lock_guard<std::mutex> lock(logMutex);
    if (options.logSink)
      options.logSink(line);
    else
      std::cerr << "somod serve: " << line << std::endl;
  }

  void accept() {
    acceptor.async_accept([this](const asio::error_code& ec, asio::ip::tcp::socket socket) {
      if (ec) {
        if (ec != asio::error::operation_aborted && !stopping) {
          log(ServerOptions::Log::Quiet, "accept failed: " + ec.message());
          accept();
        }
        return;
      }
      auto c = std::make_shared<detail::Connection>(std::move(socket), shared, nextId++);
      if (static_cast<int>(connections.size()) >= options.maxClients) {
        c->reject("server-full", "the server has " + std::to_string(options.maxClients) +
                                     " clients already; try again later");
      } else {
        connections.emplace(nextId - 1, c);
        c->start();
      }
      accept();
    });
  }

  // A stop signal (Server::signalled): the first stops gracefully, a later one closes every
  // connection at once.
  void onSignal(int signal) {
    if (stopping) {
      log(ServerOptions::Log::Quiet, "second signal: closing every connection now");
      for (auto& [id, c] : std::map(connections)) c->abort("server killed");
      return;
    }
    log(ServerOptions::Log::Quiet, std::string("signal ") +
                                       (signal == SIGINT ? "SIGINT" : "SIGTERM") +
                                       ": finishing the requests in flight");
    stop();
  }

  void stop() {
    if (stopping) return;
    stopping = true;
    asio::error_code ec;
    acceptor.close(ec);
    for (auto& [id, c] : std::map(connections)) c->stop();
    shutdownTimer.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(options.shutdownTimeout)));
    shutdownTimer.async_wait([this](const asio::error_code& e) {
      if (e) return;
      log(ServerOptions::Log::Quiet, "shutdown timeout: closing the remaining connections");
      for (auto& [id, c] : std::map(connections)) c->abort("shutdown timeout");
    });
    finishIfDone();
  }

  void finishIfDone() {
    if (!stopping || !connections.empty()) return;
    shutdownTimer.cancel();
  }
};

Server::Server(ServerOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {
  Impl& s = *impl_;
  s.shared.log = [&s](ServerOptions::Log level, const std::string& line) { s.log(level, line); };
  s.shared.closed = [&s](int id) {
    s.connections.erase(id);
    s.finishIfDone();
  };
}

Server::~Server() {
  if (impl_) {
    impl_->pool.join();
  }
}

void Server::listen() {
  Impl& s = *impl_;
  const ServerOptions& o = s.options;
  if (!isLoopback(o.host) && o.token.empty())
    throw ServiceError("listen-failed",
                       "listening on " + o.host + " (not loopback) needs a token (--token-file)");
  std::shared_ptr<const PerceptionModel> classifier;
  if (!o.modelFile.empty()) {
    formats::Diagnostics d;
    classifier = PerceptionModel::load(o.modelFile, d);
    if (!classifier)
      throw ServiceError("listen-failed", o.modelFile + ": cannot load the model" +
                                              (d.empty() ? "" : ": " + d.items().front().message));
  }
  s.worlds = std::make_unique<detail::WorldCache>(classifier, o.modelFile);
  s.shared.context.worlds = s.worlds.get();
  s.shared.context.token = o.token;
  s.shared.context.serverName = std::string("somod ") + SOMOD_RUNTIME_VERSION;
  s.shared.context.limits = {{"max_frame", o.maxFrame},
                             {"max_queued", o.maxQueued},
                             {"idle_timeout", o.idleTimeout},
                             {"read_timeout", o.readTimeout}};
  asio::error_code ec;
  const asio::ip::address address =
      asio::ip::make_address(o.host == "localhost" ? "127.0.0.1" : o.host, ec);
  if (ec) throw ServiceError("listen-failed", "'" + o.host + "' is not an IP address");
  const asio::ip::tcp::endpoint endpoint(address, o.port);
  s.acceptor.open(endpoint.protocol(), ec);
  if (!ec) s.acceptor.set_option(asio::ip::tcp::acceptor::reuse_address(true), ec);
  if (!ec) s.acceptor.bind(endpoint, ec);
  if (!ec) s.acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec)
    throw ServiceError("listen-failed", "cannot listen on " + o.host + ":" +
                                            std::to_string(o.port) + ": " + ec.message());
}

unsigned short Server::port() const {
  asio::error_code ec;
  return impl_->acceptor.local_endpoint(ec).port();
}

void Server::signalled(int signal) {
  asio::post(impl_->io, [this, signal] { impl_->onSignal(signal); });
}

void Server::run() {
  Impl& s = *impl_;
  s.accept();
  s.io.run();
  // Requests of connections that went away may still run: let them end, then drop the
  // answers they posted back.
  s.pool.join();
  s.io.restart();
  s.io.run();
}

void Server::stop() {
  asio::post(impl_->io, [this] { impl_->stop(); });
}

}  // namespace somod::runtime::service
