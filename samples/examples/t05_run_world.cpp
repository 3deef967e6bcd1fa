// t05: compile a world with the C++ runtime and step it, printing where each agent is
// every simulated second and what happened.
//
//   t05_run_world samples/worlds/door.world.json
//
// Links somod::runtime: definitions (formats) -> compiled Model -> State, as in MuJoCo.
#include <cstdio>
#include <iostream>

#include "somod/runtime/compile.h"
#include "somod/runtime/run.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: t05_run_world FILE.world.json\n";
    return 2;
  }
  namespace rt = somod::runtime;
  rt::CompileResult compiled = rt::compileWorldFile(argv[1]);
  for (const somod::formats::Diagnostic& d : compiled.diagnostics.items())
    std::cerr << somod::formats::formatDiagnostic(d) << "\n";
  if (!compiled.ok()) return 2;

  somod::formats::Diagnostics problems;
  std::unique_ptr<rt::Run> run =
      rt::Run::start(compiled.model, /*seed=*/0, /*perceiver=*/"", problems);
  if (run == nullptr) {
    for (const somod::formats::Diagnostic& d : problems.items())
      std::cerr << somod::formats::formatDiagnostic(d) << "\n";
    return 2;
  }
  const rt::Model& model = run->model();
  const long ticksPerSecond = static_cast<long>(1.0 / model.timeStep + 0.5);
  while (!run->missionsEnded() && run->state().tick < 30000) {
    run->step();
    for (const rt::Event& e : run->state().events)
      std::printf("%8.2f s  %s\n", e.time, e.message.c_str());
    if (run->state().tick % ticksPerSecond == 0)
      for (std::size_t i = 0; i < model.agents.size(); ++i) {
        const rt::AgentState& a = run->state().agents[i];
        std::printf("%8.2f s  %s at (%.2f, %.2f)\n", run->state().time,
                    model.agents[i].name.c_str(), a.x, a.y);
      }
  }
  bool completed = true;  // every mission completed (or there was none)
  for (const rt::AgentState& a : run->state().agents)
    completed = completed && (a.mission.status == rt::MissionState::Status::Completed ||
                              a.mission.status == rt::MissionState::Status::Idle);
  return completed ? 0 : 1;
}
