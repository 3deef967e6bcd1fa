// Downstream use of somod::runtime: compile the paper's grasp world, step it until the
// mission ends, and check that the installed resources are the ones in use.
#include <filesystem>
#include <iostream>

#include "somod/runtime/compile.h"
#include "somod/runtime/run.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: consumer_runtime SAMPLES_DIR [EXPECTED_PREFIX]\n";
    return 2;
  }
  namespace rt = somod::runtime;
  const std::string resources = rt::resourceDir();
  std::cout << "resources: " << resources << "\n";
  if (argc > 2 && *argv[2] != '\0') {
    namespace fs = std::filesystem;
    const fs::path expected = fs::canonical(fs::path(argv[2]) / "share" / "somod");
    if (fs::canonical(resources) != expected) {
      std::cerr << "resources should come from " << expected << "\n";
      return 1;
    }
  }
  rt::CompileResult compiled =
      rt::compileWorldFile(std::string(argv[1]) + "/worlds/grasp.world.json");
  for (const somod::formats::Diagnostic& d : compiled.diagnostics.items())
    std::cerr << somod::formats::formatDiagnostic(d) << "\n";
  if (!compiled.ok()) return 1;
  somod::formats::Diagnostics problems;
  std::unique_ptr<rt::Run> run = rt::Run::start(compiled.model, 0, "", problems);
  if (run == nullptr) return 1;
  while (!run->missionsEnded() && run->state().tick < 20000) run->step();
  const rt::MissionState& mission = run->state().agents.at(0).mission;
  std::cout << "consumer_runtime: " << run->state().tick << " ticks, mission "
            << (mission.status == rt::MissionState::Status::Completed ? "completed"
                                                                      : "not completed")
            << "\n";
  return mission.status == rt::MissionState::Status::Completed ? 0 : 1;
}
