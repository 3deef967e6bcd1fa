// somod run WORLD — runs perception-guided agents headlessly, tick by tick.
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli_common.h"
#include "somod/runtime/compile.h"
#include "somod/runtime/output.h"
#include "somod/runtime/perceivers.h"
#include "somod/runtime/service/client.h"
#include "somod/runtime/service/server.h"
#include "somod/runtime/step.h"

namespace somod::cli {

namespace {

struct Options {
  std::string world;
  double seconds = 0;
  std::int64_t ticks = 0;
  std::uint64_t seed = 0;
  std::string trace;
  std::string frames;
  double frameEvery = 0.5;
  std::string perceiver;
  std::string perception;  ///< tcp://HOST:PORT of a perception service, or empty
  std::string tokenFile;
  bool quiet = false;
};

std::string line(const runtime::Model& model, const runtime::Event& e) {
  char time[32];
  std::snprintf(time, sizeof time, "%8.2f s", e.time);
  const std::string who =
      e.agent >= 0 ? model.agents[static_cast<std::size_t>(e.agent)].name : "world";
  return std::string(time) + "  " + who + "  " + e.message;
}

/// Perception by the service at o.perception, with the world declared by file; null (and
/// the reason printed) when it cannot be reached or refuses the world.
std::unique_ptr<runtime::Perceiver> remotePerceiver(const Options& o, const runtime::Model& model) {
  namespace svc = runtime::service;
  try {
    svc::ClientOptions options;
    if (!o.tokenFile.empty()) {
      std::ifstream in(o.tokenFile);
      std::getline(in, options.token);
      while (!options.token.empty() &&
             std::isspace(static_cast<unsigned char>(options.token.back())))
        options.token.pop_back();
    }
    const svc::Endpoint where = svc::Endpoint::parse(o.perception);
    auto client = std::make_unique<svc::Client>();
    client->connect(where, options);
    // A server on another machine cannot read our files: send it their contents.
    return std::make_unique<svc::RemotePerceiver>(std::move(client), model, o.world, o.perceiver,
                                                  !svc::isLoopback(where.host));
  } catch (const svc::ServiceError& e) {
    std::cerr << "somod run: " << o.perception << ": " << e.what() << "\n";
    return nullptr;
  }
}

int run(const Options& o) {
  const std::shared_ptr<const runtime::Model> compiled = compileToRun(o.world);
  if (!compiled) return kUsage;
  const runtime::Model& model = *compiled;
  std::unique_ptr<runtime::Perceiver> perceivers;
  runtime::service::RemotePerceiver* remote = nullptr;
  if (!o.perception.empty()) {
    perceivers = remotePerceiver(o, model);
    if (!perceivers) return kFailed;
    remote = static_cast<runtime::service::RemotePerceiver*>(perceivers.get());
  } else {
    formats::Diagnostics loading;
    perceivers = runtime::makePerceivers(model, o.perceiver, loading);
    printDiagnostics(loading);
    if (!perceivers) {
      std::cerr << o.world
                << ": cannot perceive: fix the errors above, or run with --perceiver oracle\n";
      return kUsage;
    }
  }
  runtime::State state = runtime::makeState(model, o.seed);
  std::ofstream traceFile;
  std::unique_ptr<runtime::TraceWriter> trace;
  if (!o.trace.empty()) {
    traceFile.open(o.trace, std::ios::binary | std::ios::trunc);
    if (!traceFile) {
      std::cerr << o.trace << ": cannot write the trace: " << std::strerror(errno) << "\n";
      return kUsage;
    }
    trace = std::make_unique<runtime::TraceWriter>(traceFile);
    trace->write(model, state);
  }
  int frame = 0;
  auto writeFrame = [&] {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", frame++);
    const formats::Diagnostics d =
        runtime::writeTopView(model, state, (std::filesystem::path(o.frames) / name).string());
    printDiagnostics(d);
    return !d.hasErrors();
  };
  if (!o.frames.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.frames, ec);
    if (!writeFrame()) return kUsage;
  }
  const std::int64_t limit =
      o.ticks > 0 ? o.ticks
                  : static_cast<std::int64_t>(
                        std::ceil((o.seconds > 0 ? o.seconds : 600.0) / model.timeStep));
  const std::int64_t frameTicks = std::max<std::int64_t>(
      1, static_cast<std::int64_t>(std::lround(o.frameEvery / model.timeStep)));
  const auto started = std::chrono::steady_clock::now();
  while (state.tick < limit && !runtime::missionsEnded(state)) {
    runtime::step(model, state, *perceivers);
    if (remote != nullptr && !remote->failure().empty()) {
      std::cerr << "somod run: perception service failed at tick " << state.tick - 1 << ": "
                << remote->failure() << "\n";
      return kFailed;
    }
    if (!o.quiet)
      for (const runtime::Event& e : state.events) std::cout << line(model, e) << "\n";
    if (trace) trace->write(model, state);
    if (!o.frames.empty() && state.tick % frameTicks == 0) writeFrame();
  }
  if (!o.frames.empty() && state.tick % frameTicks != 0) writeFrame();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  int completed = 0, failed = 0, unfinished = 0, ongoing = 0;
  for (std::size_t i = 0; i < state.agents.size(); ++i) {
    const runtime::MissionState& m = state.agents[i].mission;
    switch (m.status) {
      case runtime::MissionState::Status::Completed:
        ++completed;
        break;
      case runtime::MissionState::Status::Failed:
        ++failed;
        break;
      case runtime::MissionState::Status::Running:
        if (m.task < static_cast<int>(model.agents[i].tasks.size()) &&
            model.agents[i].tasks[static_cast<std::size_t>(m.task)].repeat ==
                formats::kRepeatForever) {
          ++ongoing;  // a mission that repeats forever ends only at the limit
          break;
        }
        ++unfinished;
        std::cout << model.agents[i].name << ": mission " << model.agents[i].missionName
                  << " unfinished at the time limit\n";
        break;
      case runtime::MissionState::Status::Idle:
        break;
    }
  }
  char summary[256];
  std::snprintf(summary, sizeof summary,
                "summary: %lld ticks (%.2f s simulated) in %.2f s; %zu agent(s): %d completed, %d "
                "failed, %d unfinished",
                static_cast<long long>(state.tick), state.time, wall, state.agents.size(),
                completed, failed, unfinished);
  std::cout << summary
            << (ongoing > 0 ? ", " + std::to_string(ongoing) + " repeating forever" : std::string())
            << (frame > 0 ? "; " + std::to_string(frame) + " frame(s) in " + o.frames
                          : std::string())
            << "\n";
  return failed > 0 || unfinished > 0 ? kFailed : kOk;
}

}  // namespace

void addRun(CLI::App& app, int* exitCode) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("run", "Run a world's agents and their missions");
  cmd->add_option("world", o->world, "World file (.world.json)")->required();
  auto* seconds =
      cmd->add_option("--seconds", o->seconds, "Simulated seconds at most (default 600)")
          ->check(above(0, "seconds"));
  cmd->add_option("--ticks", o->ticks, "Ticks at most")
      ->check(atLeast(1, "ticks"))
      ->excludes(seconds);
  cmd->add_option("--seed", o->seed, "Seed of the run's random numbers (default: the world's)");
  cmd->add_option("--trace", o->trace, "Write a JSON Lines trace (docs/trace.md)");
  cmd->add_option("--frames", o->frames, "Write top-view PNG frames into this folder");
  cmd->add_option("--frame-every", o->frameEvery, "Seconds between frames (default 0.5)")
      ->check(above(0, "seconds"));
  cmd->add_option("--perceiver", o->perceiver, "Perceiver for every agent, overriding the world")
      ->check(CLI::IsMember({"oracle", "retina"}));
  cmd->add_option("--perception", o->perception,
                  "Perceive through a perception service (tcp://HOST:PORT, docs/protocol.md)");
  cmd->add_option("--token-file", o->tokenFile, "Token for the perception service")
      ->check(CLI::ExistingFile);
  cmd->add_flag("-q,--quiet", o->quiet, "Only the summary");
  cmd->footer(
      "Exit status: 0 every mission completed (or repeats forever), 1 one failed or did not "
      "finish, 2 bad input.");
  cmd->callback([o, exitCode] { *exitCode = run(*o); });
}

}  // namespace somod::cli
