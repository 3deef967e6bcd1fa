// The perception service as a library: the protocol's encodings round-trip exactly, URLs
// parse, and a RemotePerceiver against an in-process Server on 127.0.0.1 perceives what the
// in-process perceivers do, tick after tick, for the retinas and the oracle.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <thread>

#include "somod/runtime/compile.h"
#include "somod/runtime/perceivers.h"
#include "somod/runtime/service/client.h"
#include "somod/runtime/service/server.h"
#include "somod/runtime/step.h"

namespace rt = somod::runtime;
namespace svc = somod::runtime::service;

namespace {

const std::string kGrasp = SOMOD_SAMPLES_DIR "/worlds/grasp.world.json";

bool same(const rt::Percept& a, const rt::Percept& b) {
  auto eq = [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); };
  return a.classIndex == b.classIndex && a.instance == b.instance && a.part == b.part &&
         a.whole == b.whole && a.position == b.position && eq(a.error, b.error) &&
         eq(a.distance, b.distance) && a.confidence == b.confidence && a.seenAt == b.seenAt &&
         a.classifiedAt == b.classifiedAt && a.covariance == b.covariance &&
         a.evidence == b.evidence;
}

/// A server on a free loopback port, run on its own thread until the end of the test.
struct LocalServer {
  svc::Server server;
  std::thread thread;
  explicit LocalServer(svc::ServerOptions o = {}) : server(withFreePort(std::move(o))) {
    server.listen();
    thread = std::thread([this] { server.run(); });
  }
  ~LocalServer() {
    server.stop();
    thread.join();
  }
  static svc::ServerOptions withFreePort(svc::ServerOptions o) {
    o.port = 0;
    o.threads = 2;
    o.log = svc::ServerOptions::Log::Quiet;
    return o;
  }
  svc::Endpoint where() const { return {"127.0.0.1", server.port()}; }
};

}  // namespace

TEST(ServiceProtocol, PerceptsAndQueriesRoundTripExactly) {
  rt::Percept p;
  p.classIndex = 3;
  p.instance = 2;
  p.part = 1;
  p.whole = false;
  p.position = rt::Vec3(0.1, -1.0 / 3.0, 1e-17);
  p.error = std::numeric_limits<double>::infinity();
  p.distance = std::nan("");
  p.confidence = 0.7;
  p.seenAt = p.classifiedAt = 12.34;
  p.covariance << 0.04, 1.0 / 7.0 * 1e-3, -2e-4, 1.0 / 7.0 * 1e-3, 0.01, 3e-5, -2e-4, 3e-5, 1e-6;
  p.evidence = {-1.0 / 3.0, -9.0, 0.0, -1e-300};
  const rt::Percept back =
      svc::perceptFromJson(svc::Json::parse(svc::perceptJson(p, {"a", "b", "c", "d"}).dump()));
  EXPECT_TRUE(same(p, back));

  svc::Query q;
  q.agent = 1;
  q.tick = 99;
  q.time = 1.98;
  q.seed = 7;
  q.pose = {1, 2, 0, 0.5, -0.25, 0.3, 0.01};
  q.near = std::vector<int>{4, 0};
  q.instances.push_back({3, {0.25}, {std::nullopt, rt::Iso3(Eigen::Translation3d(1, 2, 3))}});
  q.memory = std::vector<rt::Percept>{p};
  const svc::Query r = svc::queryFromJson(svc::Json::parse(svc::queryJson(q).dump()));
  EXPECT_EQ(r.tick, 99);
  EXPECT_EQ(*r.seed, 7u);
  EXPECT_EQ(r.pose.yaw, 0.5);
  EXPECT_EQ(*r.near, (std::vector<int>{4, 0}));
  ASSERT_EQ(r.instances.size(), 1u);
  EXPECT_FALSE(r.instances[0].placed[0]);
  EXPECT_EQ(r.instances[0].placed[1]->translation(), rt::Vec3(1, 2, 3));
  EXPECT_TRUE(same(r.memory->front(), p));
}

TEST(ServiceProtocol, BadQueriesSayWhichField) {
  try {
    svc::queryFromJson(svc::Json::parse(R"({"agent": 0, "tick": 1, "time": "soon"})"));
    FAIL();
  } catch (const svc::ServiceError& e) {
    EXPECT_EQ(e.code(), "bad-message");
    EXPECT_NE(std::string(e.what()).find("'time'"), std::string::npos) << e.what();
  }
}

namespace {

// Each of `bads` (JSON text) as a percept's `field` is refused: bad-message, naming the field
// with what it must be (`says`).
void refusedAsField(svc::Json j, const std::string& field, std::initializer_list<const char*> bads,
                    const std::string& says) {
  for (const char* bad : bads) {
    j[field] = svc::Json::parse(bad);
    try {
      svc::perceptFromJson(j);
      ADD_FAILURE() << field << " " << bad;
    } catch (const svc::ServiceError& e) {
      EXPECT_EQ(e.code(), "bad-message");
      EXPECT_NE(std::string(e.what()).find("'percept/" + field + "' " + says), std::string::npos)
          << e.what();
    }
  }
}

}  // namespace

// A percept of a peer that sends no covariance (one older than the fused memory) is taken as error²
// on the diagonal; a covariance that cannot be one is refused by name.
TEST(ServiceProtocol, APerceptsCovarianceIsOptionalButMustBeOne) {
  rt::Percept p;
  p.error = 0.2;
  svc::Json j = svc::perceptJson(p, {});
  j.erase("covariance");
  EXPECT_TRUE(svc::perceptFromJson(j).covariance.isApprox(0.04 * Eigen::Matrix3d::Identity()));
  refusedAsField(j, "covariance",
                 {R"([0.1, 0, 0, 0.1, 0])", R"([-0.1, 0, 0, 0.1, 0, 0.1])",
                  R"([0.1, 0, 0, 0.1, 0, "nan"])", R"("big")"},
                 "must be an array of 6 finite");
}

// Class evidence is optional (a percept without is one of a peer from before it, or the
// oracle's); what cannot be evidence is refused by name.
TEST(ServiceProtocol, APerceptsEvidenceIsOptionalButMustBeLogsNotAboveZero) {
  rt::Percept p;
  svc::Json j = svc::perceptJson(p, {});
  EXPECT_FALSE(j.contains("evidence")) << "none: not sent";
  EXPECT_TRUE(svc::perceptFromJson(j).evidence.empty());
  refusedAsField(j, "evidence",
                 {R"([0.0, 0.5])", R"([-1, "nan"])", R"([-1, "-inf"])", R"("all")", R"([[-1]])"},
                 "must be an array of finite numbers");
}

TEST(ServiceProtocol, Urls) {
  EXPECT_EQ(svc::Endpoint::parse("tcp://127.0.0.1:7000").port, 7000);
  EXPECT_EQ(svc::Endpoint::parse("localhost:1").host, "localhost");
  EXPECT_EQ(svc::Endpoint::parse("tcp://[::1]:80").host, "::1");
  for (const char* bad : {"http://x:1", "tcp://host", "tcp://h:0", "tcp://h:99999", "h:p"})
    EXPECT_THROW(svc::Endpoint::parse(bad), svc::ServiceError) << bad;
  EXPECT_TRUE(svc::isLoopback("127.0.0.1"));
  EXPECT_TRUE(svc::isLoopback("::1"));
  EXPECT_FALSE(svc::isLoopback("0.0.0.0"));
}

class RemoteLooks : public ::testing::TestWithParam<std::string> {};

TEST_P(RemoteLooks, AreTheInProcessOnesTickAfterTick) {
  LocalServer local;
  const rt::CompileResult compiled = rt::compileWorldFile(kGrasp);
  ASSERT_TRUE(compiled.ok());
  const rt::Model& model = *compiled.model;
  somod::formats::Diagnostics d;
  auto inProcess = rt::makePerceivers(model, GetParam(), d);
  ASSERT_TRUE(inProcess);
  auto client = std::make_unique<svc::Client>();
  client->connect(local.where());
  svc::RemotePerceiver remote(std::move(client), model, kGrasp, GetParam());
  rt::State a = rt::makeState(model, 3), b = rt::makeState(model, 3);
  int seen = 0;
  for (int tick = 0; tick < 1500 && !rt::missionsEnded(a); ++tick) {
    rt::step(model, a, *inProcess);
    rt::step(model, b, remote);
    ASSERT_TRUE(remote.failure().empty()) << remote.failure();
    const auto& pa = a.agents[0].percepts;
    const auto& pb = b.agents[0].percepts;
    ASSERT_EQ(pa.size(), pb.size()) << "tick " << tick;
    for (std::size_t i = 0; i < pa.size(); ++i) ASSERT_TRUE(same(pa[i], pb[i])) << "tick " << tick;
    seen += static_cast<int>(pa.size());
  }
  EXPECT_GT(seen, 0);
}

INSTANTIATE_TEST_SUITE_P(Perceivers, RemoteLooks, ::testing::Values("oracle", "retina"));

TEST(ServiceClient, ErrorsAndALostServer) {
  auto local = std::make_unique<LocalServer>();
  svc::Client c;
  c.connect(local->where());
  EXPECT_EQ(c.hello()["version"], svc::kProtocolVersion);
  try {
    c.query({});
    FAIL();
  } catch (const svc::ServiceError& e) {
    EXPECT_EQ(e.code(), "not-declared");
  }
  EXPECT_EQ(c.request({{"type", "nope"}})["code"], "unknown-type");
  c.declareFile(kGrasp);
  EXPECT_EQ(c.query({}).agent, 0);
  local.reset();  // the server stops: the client hears goodbye, then nothing
  EXPECT_THROW(c.query({}), svc::ServiceError);
  EXPECT_FALSE(c.connected());
  svc::Client d;
  EXPECT_THROW(d.connect({"127.0.0.1", 1}), svc::ServiceError);
}

TEST(ServiceClient, DeclaresByDefinitionForAnotherMachine) {
  LocalServer local;
  const rt::CompileResult compiled = rt::compileWorldFile(kGrasp);
  ASSERT_TRUE(compiled.ok());
  const rt::Model& model = *compiled.model;
  somod::formats::Diagnostics d;
  auto inProcess = rt::makePerceivers(model, "oracle", d);
  auto client = std::make_unique<svc::Client>();
  client->connect(local.where());
  svc::RemotePerceiver remote(std::move(client), model, kGrasp, "oracle", true);
  EXPECT_EQ(remote.declared()["objects"].size(), model.instances.size());
  rt::State a = rt::makeState(model), b = rt::makeState(model);
  for (int tick = 0; tick < 300; ++tick) {
    rt::step(model, a, *inProcess);
    rt::step(model, b, remote);
    ASSERT_EQ(a.agents[0].percepts.size(), b.agents[0].percepts.size()) << "tick " << tick;
  }
  EXPECT_TRUE(remote.failure().empty()) << remote.failure();
}
