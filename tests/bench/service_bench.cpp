// The perception service against in-process perception: the same looks of the grasp world's
// agent (retina perceiver), from 1, 8 and 64 clients at once; queries per second and the
// 50th and 99th percentile latency of one look. Each client has its own connection (remote)
// or its own run state (in-process); the server runs in this process on 127.0.0.1.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <thread>

#include "somod/runtime/compile.h"
#include "somod/runtime/perceivers.h"
#include "somod/runtime/service/client.h"
#include "somod/runtime/service/server.h"

namespace rt = somod::runtime;
namespace svc = somod::runtime::service;
using Clock = std::chrono::steady_clock;

namespace {

const std::string kWorld = SOMOD_SAMPLES_DIR "/worlds/grasp.world.json";
constexpr int kLooksPerRound = 2048;  // looks of all clients together per iteration

struct Shared {
  std::shared_ptr<const rt::Model> model;
  std::unique_ptr<rt::AgentPerceivers> perceivers;
  std::unique_ptr<svc::Server> server;
  std::thread serving;
  Shared() {
    model = rt::compileWorldFile(kWorld).model;
    somod::formats::Diagnostics d;
    perceivers = rt::makePerceivers(*model, "retina", d);
    svc::ServerOptions o;
    o.port = 0;
    o.maxClients = 256;
    o.log = svc::ServerOptions::Log::Quiet;
    server = std::make_unique<svc::Server>(o);
    server->listen();
    serving = std::thread([this] { server->run(); });
  }
  ~Shared() {
    server->stop();
    serving.join();
  }
};

Shared& shared() {
  static Shared s;
  return s;
}

/// Look k of a client: the agent at its start, the head sweeping left and right.
rt::service::AgentPose pose(int k) {
  rt::service::AgentPose p;
  p.x = -1.0;
  p.yaw = 0.5 * std::sin(0.05 * k);
  p.tilt = 0.3;
  return p;
}

struct Latencies {
  std::vector<double> seconds;
  void report(benchmark::State& state, double wall) {
    std::sort(seconds.begin(), seconds.end());
    const auto at = [&](double q) {
      return seconds[std::min(seconds.size() - 1, static_cast<std::size_t>(q * seconds.size()))];
    };
    state.counters["qps"] = static_cast<double>(seconds.size()) / wall;
    state.counters["p50_us"] = 1e6 * at(0.50);
    state.counters["p99_us"] = 1e6 * at(0.99);
  }
};

/// Runs `clients` threads, each doing its share of a round's looks through `look`, and
/// collects every look's latency.
template <class Look>
void rounds(benchmark::State& state, int clients, Look&& look) {
  Latencies all;
  double wall = 0.0;
  int tick = 0;
  for (auto _ : state) {
    const int each = std::max(1, kLooksPerRound / clients);
    std::vector<std::vector<double>> per(static_cast<std::size_t>(clients));
    const auto start = Clock::now();
    std::vector<std::thread> threads;
    for (int c = 0; c < clients; ++c)
      threads.emplace_back([&, c] {
        for (int k = 0; k < each; ++k) {
          const auto t0 = Clock::now();
          look(c, tick + k);
          per[static_cast<std::size_t>(c)].push_back(
              std::chrono::duration<double>(Clock::now() - t0).count());
        }
      });
    for (std::thread& t : threads) t.join();
    wall += std::chrono::duration<double>(Clock::now() - start).count();
    tick += each;
    for (const auto& v : per) all.seconds.insert(all.seconds.end(), v.begin(), v.end());
  }
  all.report(state, wall);
}

void BM_RemoteLook(benchmark::State& state) {
  Shared& s = shared();
  const int clients = static_cast<int>(state.range(0));
  std::vector<std::unique_ptr<svc::Client>> connections;
  for (int c = 0; c < clients; ++c) {
    connections.push_back(std::make_unique<svc::Client>());
    connections.back()->connect({"127.0.0.1", s.server->port()});
    connections.back()->declareFile(kWorld, "retina");
  }
  rounds(state, clients, [&](int c, int k) {
    svc::Query q;
    q.tick = k;
    q.time = k * s.model->timeStep;
    q.pose = pose(k);
    q.near.emplace();
    for (std::size_t i = 0; i < s.model->instances.size(); ++i)
      q.near->push_back(static_cast<int>(i));
    benchmark::DoNotOptimize(connections[static_cast<std::size_t>(c)]->query(q));
  });
  for (auto& c : connections) c->goodbye();
}

void BM_InProcessLook(benchmark::State& state) {
  Shared& s = shared();
  const int clients = static_cast<int>(state.range(0));
  std::vector<rt::State> states(static_cast<std::size_t>(clients), rt::makeState(*s.model));
  rounds(state, clients, [&](int c, int k) {
    rt::State& st = states[static_cast<std::size_t>(c)];
    rt::AgentState& a = st.agents[0];
    const auto p = pose(k);
    a.x = p.x;
    a.yaw = p.yaw;
    a.tilt = p.tilt;
    st.tick = k;
    st.time = k * s.model->timeStep;
    a.near.clear();
    for (std::size_t i = 0; i < st.instances.size(); ++i)
      a.near.emplace_back(static_cast<int>(i), 0.0);
    rt::Rng rng = rt::Rng::stream(st.seed, st.tick, 0);
    std::vector<rt::Percept> out;
    s.perceivers->perceive(*s.model, st, 0, rng, out);
    a.percepts = out;
    benchmark::DoNotOptimize(out);
  });
}

}  // namespace

BENCHMARK(BM_InProcessLook)->Arg(1)->Arg(8)->Arg(64)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RemoteLook)->Arg(1)->Arg(8)->Arg(64)->UseRealTime()->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
