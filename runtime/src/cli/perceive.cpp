// somod perceive — pictures of what an agent's eyes see (the paper's Figures 4 and 6).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli_common.h"
#include "somod/formats/io.h"
#include "somod/runtime/compile.h"
#include "somod/runtime/output.h"
#include "somod/runtime/perceivers.h"
#include "somod/runtime/step.h"
#include "somod/runtime/training.h"

namespace somod::cli {

namespace {

// What a look says when its foveal view holds too little of a silhouette (perception.md).
constexpr const char* kNoSilhouette = "too little of a silhouette in focus to classify";
constexpr double kUntilSeconds = 600.0;  // simulated seconds --until-* goes on for at most

struct Options {
  std::string world;
  std::string agent;
  std::int64_t tick = 0;
  bool untilAttended = false;
  bool untilRecognised = false;
  std::string png;
  std::vector<std::string> training;
  int view = 0;
  std::string retina = "1d";
  std::string model;
};

std::string fixed(double x, int digits) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, x);
  return b;
}

int trainingView(const Options& o) {
  std::vector<runtime::ObjectModel> objects;
  runtime::MeshCache meshes;
  for (const std::string& path : o.training) {
    formats::ObjectRead read = formats::readObjectFile(path);
    printDiagnostics(read.diagnostics);
    if (!read.ok()) return kUsage;
    formats::Diagnostics d;
    auto compiled = runtime::compileObject(
        std::make_shared<const formats::SmartObject>(std::move(*read.object)), {}, meshes, d);
    printDiagnostics(d);
    if (!compiled) return kUsage;
    objects.push_back(std::move(*compiled));
  }
  runtime::TrainingOptions t;
  if (o.retina == "2d") {
    t.pipeline.retina.width = 64;
    t.pipeline.retina.height = 64;
  }
  const runtime::TrainingScenes scenes(objects);
  int label = -1;
  double distance = 0;
  const runtime::Look look = scenes.look(o.view, t, 1, label, distance);
  std::vector<std::string> caption{"training view " + std::to_string(o.view) + ": " +
                                   scenes.classes()[static_cast<std::size_t>(label)] + " at " +
                                   fixed(distance, 2) + " m, " + t.pipeline.describe()};
  if (look.observation) {
    const runtime::Foveal& f = look.observation->fovea;
    caption.push_back("foveal view " + std::to_string(f.patch.width) + " x " +
                      std::to_string(f.patch.height) + ", " + fixed(1000 * f.metresPerColumn, 1) +
                      " mm per column, " + fixed(1000 * f.metresPerRow, 1) + " mm per row");
    std::string features;
    for (std::size_t i = 0; i < std::min<std::size_t>(look.observation->features.size(), 13); ++i)
      features += fixed(look.observation->features[i], 2) + " ";
    caption.push_back(features.empty() ? kNoSilhouette : "features: " + features + "...");
  } else {
    caption.push_back("no region in focus");
  }
  const formats::Diagnostics d = runtime::writeLookPicture(look, caption, o.png);
  printDiagnostics(d);
  return d.hasErrors() ? kUsage : kOk;
}

int worldView(const Options& o) {
  const std::shared_ptr<const runtime::Model> compiled = compileToRun(o.world);
  if (!compiled) return kUsage;
  const runtime::Model& model = *compiled;
  int agent = o.agent.empty() && model.agents.size() == 1 ? 0 : model.findAgent(o.agent);
  if (agent < 0) {
    std::cerr << o.world << ": "
              << (o.agent.empty() ? "give --agent:" : "no agent '" + o.agent + "':")
              << " the world's agents are";
    for (const runtime::AgentModel& a : model.agents) std::cerr << " '" << a.name << "'";
    std::cerr << "\n";
    return kUsage;
  }
  formats::Diagnostics loading;
  auto perceivers = runtime::makePerceivers(model, "", loading);
  printDiagnostics(loading);
  if (!perceivers) return kUsage;
  // The eyes of the picture: the agent's own retina perceiver, or one with --model.
  std::unique_ptr<runtime::RetinaPerceiver> own;
  const runtime::RetinaPerceiver* eyes =
      dynamic_cast<const runtime::RetinaPerceiver*>(&perceivers->of(agent));
  if (eyes == nullptr || !o.model.empty()) {
    const std::string file = o.model.empty() ? runtime::perceptionModelFile(model, agent) : o.model;
    formats::Diagnostics d;
    std::shared_ptr<const runtime::PerceptionModel> classifier =
        runtime::PerceptionModel::load(file, d);
    if (classifier) d.append(runtime::checkPerceptionModel(model, agent, *classifier, file));
    printDiagnostics(d);
    if (d.hasErrors()) return kUsage;
    own = std::make_unique<runtime::RetinaPerceiver>(model, classifier);
    eyes = own.get();
  }
  runtime::State state = runtime::makeState(model);
  while (state.tick < o.tick) runtime::step(model, state, *perceivers);
  const auto lookNow = [&] {
    runtime::Rng rng = runtime::Rng::stream(state.seed, state.tick,
                                            0x9e3779b9u + static_cast<std::uint64_t>(agent));
    return eyes->glance(model, state, agent, rng,
                        state.agents[static_cast<std::size_t>(agent)].percepts);
  };
  runtime::RetinaPerceiver::Glance g = lookNow();
  // --until-attended: on, tick by tick, to the first look that attends a region (and with
  // --until-recognised, whose region is classified as a class, not unknown), while the
  // missions run and for at most kUntilSeconds of simulated time.
  const bool goOn = o.untilAttended || o.untilRecognised;
  const auto wanted = [&] {
    return o.untilRecognised ? g.percept && g.percept->classIndex >= 0 : g.look.focus >= 0;
  };
  const std::int64_t lastTick =
      state.tick + static_cast<std::int64_t>(std::ceil(kUntilSeconds / model.timeStep));
  while (goOn && !wanted() && state.tick < lastTick && !runtime::missionsEnded(state)) {
    runtime::step(model, state, *perceivers);
    g = lookNow();
  }
  const bool notFound = goOn && !wanted();
  const runtime::AgentModel& am = model.agents[static_cast<std::size_t>(agent)];
  std::vector<std::string> caption{am.name + " at tick " + std::to_string(state.tick) + " (" +
                                   fixed(state.time, 2) + " s), " +
                                   eyes->classifier().pipeline().describe() + ", " +
                                   std::to_string(g.look.regions.size()) + " region(s)"};
  if (g.percept) {
    const runtime::Percept& p = *g.percept;
    std::string what =
        p.classIndex >= 0 ? model.classes[static_cast<std::size_t>(p.classIndex)] : "unknown";
    what += g.look.observation->features.empty() ? " (" + std::string(kNoSilhouette) + ")"
                                                 : " (" + fixed(100 * p.confidence, 0) + "%)";
    if (p.instance >= 0) {
      what += p.whole ? ": instance " : ": part ";
      what += model.instances[static_cast<std::size_t>(p.instance)].name;
      if (p.part >= 0)
        what += "/" + model
                          .objects[static_cast<std::size_t>(
                              model.instances[static_cast<std::size_t>(p.instance)].object)]
                          .parts[static_cast<std::size_t>(p.part)]
                          .name;
    }
    caption.push_back("attended: " + what + " at " + fixed(p.distance, 2) + " m (+/- " +
                      fixed(p.error, 3) + " m)");
    const runtime::Foveal& f = g.look.observation->fovea;
    if (f.stereoDepth) caption.push_back("sizes at " + fixed(f.depth, 2) + " m by foveal stereo");
    const int truth = g.look.observation->truthInstance;
    caption.push_back(
        "really there: " +
        (truth >= 0 ? model.instances[static_cast<std::size_t>(truth)].name : "nothing"));
  } else {
    caption.push_back(g.look.regions.empty() ? "nothing in view" : "no region attended");
  }
  const auto specks = std::count(g.passedOver.begin(), g.passedOver.end(), 1);
  if (specks > 0)
    caption.push_back("passed over " + std::to_string(specks) +
                      " speck(s) of noise the ticks before did not show (grey)");
  for (const std::string& line : caption) std::cout << line << "\n";
  const formats::Diagnostics d = runtime::writeLookPicture(g.look, caption, o.png, g.passedOver);
  printDiagnostics(d);
  if (d.hasErrors()) return kUsage;
  if (notFound) {
    std::cerr << o.world << ": " << am.name
              << (o.untilRecognised ? " recognised nothing" : " attended no region")
              << " from tick " << o.tick << " to tick " << state.tick << " ("
              << (runtime::missionsEnded(state) ? "its missions ended"
                                                : fixed(kUntilSeconds, 0) + " s simulated")
              << "); the picture is of the last look\n";
    return kFailed;
  }
  return kOk;
}

}  // namespace

void addPerceive(CLI::App& app, int* exitCode) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("perceive", "Picture what an agent's retinas see (or a training view)");
  cmd->add_option("world", o->world, "World file (.world.json)");
  cmd->add_option("--agent", o->agent, "The agent whose eyes to show");
  cmd->add_option("--tick", o->tick, "Run this many ticks first")->check(atLeast(0, "ticks"));
  cmd->add_flag("--until-attended", o->untilAttended,
                "Then go on to the first tick whose look attends a region (a saccade; within "
                "600 simulated seconds, while the missions run)");
  cmd->add_flag("--until-recognised", o->untilRecognised,
                "Then go on to the first tick whose look classifies the region it attends as "
                "a class, not unknown (as --until-attended)");
  cmd->add_option("--png", o->png, "Picture to write")->required();
  cmd->add_option("--training", o->training,
                  "Show a training view of these object files instead of a world");
  cmd->add_option("--view", o->view, "Which training view")->check(atLeast(0, "a view number"));
  cmd->add_option("--retina", o->retina, "Training views: 1d or 2d")
      ->check(CLI::IsMember({"1d", "2d"}));
  cmd->add_option("--model", o->model,
                  "Perception model (default: the agent's, or the shipped default for its retina)");
  cmd->callback([o, exitCode] {
    if (!o->training.empty()) {
      if (o->untilAttended || o->untilRecognised) {
        std::cerr << "somod perceive: --until-" << (o->untilRecognised ? "recognised" : "attended")
                  << " goes on through a world's run; a training view is one look\n";
        *exitCode = kUsage;
        return;
      }
      *exitCode = trainingView(*o);
      return;
    }
    if (o->world.empty()) {
      std::cerr << "somod perceive: give a world (and --agent), or --training OBJECTS\n";
      *exitCode = kUsage;
      return;
    }
    *exitCode = worldView(*o);
  });
}

}  // namespace somod::cli
