// somod perceive — pictures of what an agent's eyes see (the paper's Figures 4 and 6).
#include <cstdio>
#include <iostream>

#include "cli_common.h"
#include "somod/formats/io.h"
#include "somod/runtime/compile.h"
#include "somod/runtime/output.h"
#include "somod/runtime/training.h"

namespace somod::cli {

namespace {

struct Options {
  std::string world;
  std::string agent;
  std::int64_t tick = 0;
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
    auto compiled = runtime::compileObject(std::make_shared<const formats::SmartObject>(std::move(*read.object)), {}, meshes, d);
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
  std::vector<std::string> caption{"training view " + std::to_string(o.view) + ": " + scenes.classes()[static_cast<std::size_t>(label)] +
                                   " at " + fixed(distance, 2) + " m, " + t.pipeline.describe()};
  if (look.observation) {
    const runtime::Foveal& f = look.observation->fovea;
    caption.push_back("foveal view " + std::to_string(f.patch.width) + " x " + std::to_string(f.patch.height) + ", " +
                      fixed(1000 * f.metresPerColumn, 1) + " mm per column, " + fixed(1000 * f.metresPerRow, 1) + " mm per row");
    std::string features;
    for (std::size_t i = 0; i < std::min<std::size_t>(look.observation->features.size(), 13); ++i)
      features += fixed(look.observation->features[i], 2) + " ";
    caption.push_back("features: " + features + "...");
  } else {
    caption.push_back("no region in focus");
  }
  const formats::Diagnostics d = runtime::writeLookPicture(look, caption, o.png);
  printDiagnostics(d);
  return d.hasErrors() ? kUsage : kOk;
}

}  // namespace

void addPerceive(CLI::App& app, int* exitCode) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("perceive", "Picture what an agent's retinas see (or a training view)");
  cmd->add_option("world", o->world, "World file (.world.json)");
  cmd->add_option("--agent", o->agent, "The agent whose eyes to show");
  cmd->add_option("--tick", o->tick, "Run this many ticks first")->check(CLI::NonNegativeNumber);
  cmd->add_option("--png", o->png, "Picture to write")->required();
  cmd->add_option("--training", o->training, "Show a training view of these object files instead of a world");
  cmd->add_option("--view", o->view, "Which training view")->check(CLI::NonNegativeNumber);
  cmd->add_option("--retina", o->retina, "Training views: 1d or 2d")->check(CLI::IsMember({"1d", "2d"}));
  cmd->add_option("--model", o->model, "Perception model (default: the world's, or resources/models/default.yml)");
  cmd->callback([o, exitCode] {
    if (!o->training.empty()) {
      *exitCode = trainingView(*o);
      return;
    }
    std::cerr << "somod perceive: give a world and --agent, or --training OBJECTS\n";
    *exitCode = kUsage;
  });
}

}  // namespace somod::cli
