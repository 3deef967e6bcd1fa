// A world of n agents (the grasp world's agent, oracle perception, a short look-and-wait
// mission) written beside the samples copied into a folder: the load for the viewport's
// 100-agent test and benchmark.
#pragma once

#include <QString>

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace somod::modeler::test {

/// Writes dir/worlds/crowd.world.json (and its mission) from dir/worlds/grasp.world.json
/// with n agents on a 0.8 m grid; returns its path.
inline QString crowdWorld(const QString& dir, int n) {
  using Json = nlohmann::json;
  std::ifstream in((dir + "/worlds/grasp.world.json").toStdString());
  Json w = Json::parse(in);
  Json agent = w["agents"][0];
  agent["perception"]["perceiver"] = "oracle";
  agent["mission"] = "crowd.mission";
  w["agents"] = Json::array();
  for (int i = 0; i < n; ++i) {
    Json a = agent;
    a["name"] = "agent" + std::to_string(i);
    a["pose"]["translation"] = {-8.0 + (i % 10) * 0.8, -4.0 + (i / 10) * 0.8, 0.0};
    w["agents"].push_back(a);
  }
  std::ofstream(dir.toStdString() + "/worlds/crowd.mission")
      << "mission crowd\n\ntask look\n  find cone within 6.0\n  wait 20.0\nend\n";
  std::ofstream(dir.toStdString() + "/worlds/crowd.world.json") << w.dump(2);
  return dir + "/worlds/crowd.world.json";
}

}  // namespace somod::modeler::test
