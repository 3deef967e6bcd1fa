// somod serve — perception as a service over TCP (docs/protocol.md).
#include <pthread.h>

#include <atomic>
#include <csignal>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "cli_common.h"
#include "somod/runtime/service/server.h"

namespace somod::cli {

namespace {

struct Options {
  std::string listen = "127.0.0.1:" + std::to_string(runtime::service::kDefaultPort);
  std::string model;
  int threads = 0;
  int maxClients = 64;
  std::string tokenFile;
  std::size_t maxFrame = runtime::service::kDefaultMaxFrame;
  int maxQueued = 8;
  double idleTimeout = 300.0;
  double readTimeout = 10.0;
  bool quiet = false;
  bool verbose = false;
};

int serve(const Options& o) {
  namespace svc = runtime::service;
  svc::ServerOptions s;
  const std::size_t colon = o.listen.rfind(':');
  if (colon == std::string::npos || colon + 1 == o.listen.size()) {
    std::cerr << "somod serve: --listen must be HOST:PORT, not '" << o.listen << "'\n";
    return kUsage;
  }
  s.host = o.listen.substr(0, colon);
  if (s.host.size() > 2 && s.host.front() == '[') s.host = s.host.substr(1, s.host.size() - 2);
  try {
    const int port = std::stoi(o.listen.substr(colon + 1));
    if (port < 0 || port > 65535) throw std::out_of_range("port");
    s.port = static_cast<unsigned short>(port);
  } catch (const std::exception&) {
    std::cerr << "somod serve: the port of --listen must be 0 to 65535\n";
    return kUsage;
  }
  if (!o.tokenFile.empty()) {
    std::ifstream in(o.tokenFile);
    std::stringstream text;
    text << in.rdbuf();
    s.token = text.str();
    while (!s.token.empty() && std::isspace(static_cast<unsigned char>(s.token.back())))
      s.token.pop_back();
    if (!in || s.token.empty()) {
      std::cerr << "somod serve: " << o.tokenFile << ": cannot read a token from it\n";
      return kUsage;
    }
  }
  s.modelFile = o.model;
  s.threads = o.threads;
  s.maxClients = o.maxClients;
  s.maxFrame = o.maxFrame;
  s.maxQueued = o.maxQueued;
  s.idleTimeout = o.idleTimeout;
  s.readTimeout = o.readTimeout;
  s.log = o.quiet     ? svc::ServerOptions::Log::Quiet
          : o.verbose ? svc::ServerOptions::Log::Verbose
                      : svc::ServerOptions::Log::Normal;
  // SIGINT and SIGTERM are blocked in this thread before the server starts any, so in every
  // thread, and taken by one thread that waits for them (sigwait): no signal meets its
  // default action (killing the process) between the first line of stdout and the exit.
  sigset_t stops;
  sigemptyset(&stops);
  sigaddset(&stops, SIGINT);
  sigaddset(&stops, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stops, nullptr);
  svc::Server server(s);
  try {
    server.listen();
  } catch (const svc::ServiceError& e) {
    std::cerr << "somod serve: " << e.what() << "\n";
    return kUsage;
  }
  std::atomic<bool> done{false};
  std::thread waiter([&] {
    for (;;) {
      int signal = 0;
      if (sigwait(&stops, &signal) != 0) continue;
      if (done) return;
      server.signalled(signal);
    }
  });
  // The first line of stdout says where, so that scripts can use --listen HOST:0.
  std::cout << "listening on " << s.host << ":" << server.port() << std::endl;
  server.run();
  // Wake the waiter; signals from now on stay blocked and pending, and go with the process.
  done = true;
  pthread_kill(waiter.native_handle(), SIGTERM);
  waiter.join();
  std::cerr << "somod serve: stopped\n";
  return kOk;
}

}  // namespace

void addServe(CLI::App& app, int* exitCode) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("serve", "Serve perception over TCP to other programs (docs/protocol.md)");
  cmd->add_option("--listen", o->listen,
                  "HOST:PORT to listen on (default 127.0.0.1:7878; port 0: any free one)");
  cmd->add_option("--model", o->model, "Classifier for every retina agent (default: theirs)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--threads", o->threads, "Perception threads (default: the cores)")
      ->check(within(1, 256, "threads"));
  cmd->add_option("--max-clients", o->maxClients, "Connections at once (default 64)")
      ->check(within(1, 100000, "connections"));
  cmd->add_option("--token-file", o->tokenFile,
                  "File holding the token clients must send (required off loopback)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--max-frame", o->maxFrame, "Largest request frame, bytes (default 1 MiB)")
      ->check(within(1024, 1 << 30, "bytes"));
  cmd->add_option("--max-queued", o->maxQueued, "Requests waiting per connection (default 8)")
      ->check(within(1, 1024, "requests"));
  cmd->add_option("--idle-timeout", o->idleTimeout, "Seconds without a request (default 300)")
      ->check(within(0.01, 1e6, "seconds"));
  cmd->add_option("--read-timeout", o->readTimeout,
                  "Seconds from a frame's first byte to its end (default 10)")
      ->check(within(0.01, 1e6, "seconds"));
  auto* quiet = cmd->add_flag("-q,--quiet", o->quiet, "Log only start, stop and failures");
  cmd->add_flag("-v,--verbose", o->verbose, "Log every request too")->excludes(quiet);
  cmd->footer(
      "Stops on SIGINT or SIGTERM after answering the requests in flight. Exit status: 0 "
      "stopped, 2 bad options or cannot listen.");
  cmd->callback([o, exitCode] { *exitCode = serve(*o); });
}

}  // namespace somod::cli
