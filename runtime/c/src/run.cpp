// Runs in the C API: compile a world, start, step, and the events of the last step.
#include "guard.h"
#include "handles.h"
#include "somod/formats/io.h"
#include "somod/runtime/compile.h"

namespace somod::c {

namespace {

namespace rt = somod::runtime;

somod_status startRun(rt::CompileResult compiled, uint64_t seed, const char* perceiver,
                      somod_run** run, somod_diagnostics** diagnostics) {
  formats::Diagnostics found = compiled.diagnostics;
  if (!compiled.ok()) {
    giveDiagnostics(diagnostics, found);
    return fail(SOMOD_ERROR_INVALID_INPUT,
                "the world has errors and cannot run: " + firstError(found));
  }
  std::unique_ptr<rt::Run> started =
      rt::Run::start(compiled.model, seed, perceiver != nullptr ? perceiver : "", found);
  giveDiagnostics(diagnostics, found);
  if (started == nullptr) return fail(SOMOD_ERROR_UNSUPPORTED, firstError(found));
  auto handle = std::make_unique<somod_run>();
  handle->run = std::move(started);
  const rt::Model& model = handle->run->model();
  for (const rt::InstanceModel& im : model.instances) {
    const rt::ObjectModel& om = model.objects[static_cast<std::size_t>(im.object)];
    handle->instances.push_back({im.name.c_str(), om.className.c_str(), om.file.c_str(),
                                 om.variables.size(), om.actions.size(), om.parts.size()});
  }
  const std::size_t agents = model.agents.size(), instances = model.instances.size();
  handle->agents.resize(agents);
  handle->arms.resize(agents);
  handle->percepts.resize(agents);
  handle->variables.resize(instances);
  handle->actions.resize(instances);
  handle->parts.resize(instances);
  *run = handle.release();
  return SOMOD_OK;
}

}  // namespace

}  // namespace somod::c

using namespace somod::c;  // NOLINT: the entry points below are thin

extern "C" {

somod_status somod_run_create(const somod_world* world, uint64_t seed, const char* perceiver,
                              somod_run** run, somod_diagnostics** diagnostics) {
  if (diagnostics != nullptr) *diagnostics = nullptr;
  if (run != nullptr) *run = nullptr;
  return guard(__func__, [&](const char* fn) {
    if (world == nullptr) return failNull(fn, "world");
    if (run == nullptr) return failNull(fn, "run");
    return startRun(somod::runtime::compileWorld(world->world), seed, perceiver, run, diagnostics);
  });
}

somod_status somod_run_create_file(const char* path, uint64_t seed, const char* perceiver,
                                   somod_run** run, somod_diagnostics** diagnostics) {
  if (diagnostics != nullptr) *diagnostics = nullptr;
  if (run != nullptr) *run = nullptr;
  return guard(__func__, [&](const char* fn) {
    if (path == nullptr) return failNull(fn, "path");
    if (run == nullptr) return failNull(fn, "run");
    somod::runtime::CompileResult compiled = somod::runtime::compileWorldFile(path);
    if (compiled.model == nullptr) {
      bool unreadable = false;
      for (const somod::formats::Diagnostic& d : compiled.diagnostics.items())
        unreadable = unreadable || (d.code == "unreadable" && d.file == path);
      if (unreadable) {
        giveDiagnostics(diagnostics, compiled.diagnostics);
        return fail(SOMOD_ERROR_IO, firstError(compiled.diagnostics));
      }
    }
    return startRun(std::move(compiled), seed, perceiver, run, diagnostics);
  });
}

void somod_run_destroy(somod_run* run) {
  delete run;
}

somod_status somod_run_step(somod_run* run, int64_t ticks) {
  return guard(__func__, [&](const char* fn) {
    if (run == nullptr) return failNull(fn, "run");
    if (ticks < 1)
      return fail(SOMOD_ERROR_INVALID_ARGUMENT,
                  std::string(fn) + ": ticks must be at least 1, not " + std::to_string(ticks));
    run->events.clear();
    run->eventInfos.clear();
    for (int64_t i = 0; i < ticks; ++i) {
      run->run->step();
      const std::vector<somod::runtime::Event>& e = run->run->state().events;
      run->events.insert(run->events.end(), e.begin(), e.end());
    }
    const somod::runtime::Model& model = run->run->model();
    for (const somod::runtime::Event& e : run->events) {
      const char* agent =
          e.agent >= 0 ? model.agents[static_cast<std::size_t>(e.agent)].name.c_str() : "";
      run->eventInfos.push_back({e.tick, e.time, agent, e.kind.c_str(), e.message.c_str()});
    }
    return SOMOD_OK;
  });
}

int64_t somod_run_tick(const somod_run* run) {
  return guardValue<int64_t>(__func__, -1, [&](const char* fn) -> int64_t {
    return run == nullptr ? (failNull(fn, "run"), -1) : run->run->state().tick;
  });
}

double somod_run_time(const somod_run* run) {
  return guardValue<double>(__func__, -1.0, [&](const char* fn) {
    return run == nullptr ? (failNull(fn, "run"), -1.0) : run->run->state().time;
  });
}

int somod_run_missions_ended(const somod_run* run) {
  return guardValue<int>(__func__, 0, [&](const char* fn) {
    return run == nullptr ? missing<int>(fn, "run") : (run->run->missionsEnded() ? 1 : 0);
  });
}

size_t somod_run_event_count(const somod_run* run) {
  return guardValue<size_t>(__func__, 0, [&](const char* fn) {
    return run == nullptr ? missing<size_t>(fn, "run") : run->eventInfos.size();
  });
}

const somod_event* somod_run_event(const somod_run* run, size_t index) {
  return guardValue<const somod_event*>(__func__, nullptr, [&](const char* fn) {
    if (run == nullptr) return missing<const somod_event*>(fn, "run");
    return itemAt(fn, "event", run->eventInfos, index);
  });
}

}  // extern "C"
