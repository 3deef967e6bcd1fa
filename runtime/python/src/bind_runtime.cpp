// The runtime in the _somod extension: compiled worlds (Model) and runs (Run). The somod
// package wraps these (somod/runtime.py).
#include <pybind11/stl.h>

#include "bindings.h"
#include "convert.h"
#include "somod/runtime/compile.h"
#include "somod/runtime/run.h"
#include "state_to_py.h"

namespace somod::python {

namespace rt = somod::runtime;

namespace {

/// A compiled world, shared by the runs made from it.
struct ModelRef {
  std::shared_ptr<const rt::Model> model;
};

/// A run and the events of its last step.
struct RunRef {
  std::unique_ptr<rt::Run> run;
};

py::tuple compiled(rt::CompileResult result) {
  py::object model = result.ok() ? py::cast(ModelRef{result.model}) : py::none();
  return py::make_tuple(model, diagnosticsToPy(result.diagnostics));
}

std::vector<std::string> instanceNames(const rt::Model& m) {
  std::vector<std::string> out;
  for (const rt::InstanceModel& i : m.instances) out.push_back(i.name);
  return out;
}

std::vector<std::string> agentNames(const rt::Model& m) {
  std::vector<std::string> out;
  for (const rt::AgentModel& a : m.agents) out.push_back(a.name);
  return out;
}

std::size_t checked(std::size_t index, std::size_t count, const char* what) {
  if (index >= count)
    throw py::index_error(std::string(what) + " index " + std::to_string(index) +
                          " is out of range (" + std::to_string(count) + " in all)");
  return index;
}

void bindModel(py::module_& m) {
  py::class_<ModelRef>(m, "Model", "A compiled world: immutable, shared by its runs.")
      .def_property_readonly(
          "name", [](const ModelRef& r) { return r.model->name; }, "The world's name.")
      .def_property_readonly(
          "file", [](const ModelRef& r) { return r.model->file; }, "The world file.")
      .def_property_readonly(
          "time_step", [](const ModelRef& r) { return r.model->timeStep; }, "Seconds per tick.")
      .def_property_readonly(
          "seed", [](const ModelRef& r) { return r.model->seed; }, "The world's seed.")
      .def_property_readonly(
          "classes", [](const ModelRef& r) { return r.model->classes; },
          "Sorted class names of the world's objects (perception's class indices).")
      .def_property_readonly(
          "instances", [](const ModelRef& r) { return instanceNames(*r.model); },
          "Names of the object instances, in world order.")
      .def_property_readonly(
          "agents", [](const ModelRef& r) { return agentNames(*r.model); },
          "Names of the agents, in world order.");
  m.def(
      "compile_world_file",
      [](const std::string& path) { return compiled(rt::compileWorldFile(path)); }, py::arg("path"),
      "Reads and compiles a world file: (Model or None, diagnostics).");
  m.def(
      "compile_world",
      [](py::handle world) { return compiled(rt::compileWorld(worldFromPy(world))); },
      py::arg("world"),
      "Compiles a World (its path anchors its files): (Model or None, diagnostics).");
  m.def("perceiver_names", &rt::perceiverNames, "The perceivers this build can make.");
}

void bindRun(py::module_& m) {
  py::class_<RunRef>(m, "Run", "A world being run: its state and perceiver.")
      .def(
          "step",
          [](RunRef& r, std::int64_t ticks) {
            if (ticks < 1) throw py::value_error("ticks must be at least 1");
            std::vector<rt::Event> events;
            {
              py::gil_scoped_release release;
              for (std::int64_t i = 0; i < ticks; ++i) {
                r.run->step();
                const std::vector<rt::Event>& e = r.run->state().events;
                events.insert(events.end(), e.begin(), e.end());
              }
            }
            return listToPy(events,
                            [&r](const rt::Event& e) { return eventToPy(r.run->model(), e); });
          },
          py::arg("ticks") = 1, "Advances ticks ticks; returns their events.")
      .def_property_readonly(
          "tick", [](const RunRef& r) { return r.run->state().tick; }, "Ticks done.")
      .def_property_readonly(
          "time", [](const RunRef& r) { return r.run->state().time; }, "Simulated seconds.")
      .def_property_readonly(
          "missions_ended", [](const RunRef& r) { return r.run->missionsEnded(); },
          "Whether every agent's mission has ended.")
      .def_property_readonly(
          "perceiver", [](const RunRef& r) { return r.run->perceiverName(); },
          "The perceiver every agent uses.")
      .def_property_readonly(
          "model", [](const RunRef& r) { return ModelRef{r.run->sharedModel()}; },
          "The compiled world.")
      .def(
          "agent",
          [](const RunRef& r, std::size_t i) {
            return agentStateToPy(r.run->model(), r.run->state(),
                                  checked(i, r.run->model().agents.size(), "agent"));
          },
          py::arg("index"), "Agent index now.")
      .def(
          "instance",
          [](const RunRef& r, std::size_t i) {
            return instanceStateToPy(r.run->model(), r.run->state(),
                                     checked(i, r.run->model().instances.size(), "instance"));
          },
          py::arg("index"), "Instance index now.");
  m.def(
      "start_run",
      [](const ModelRef& model, std::uint64_t seed, const std::string& perceiver) {
        formats::Diagnostics diagnostics;
        std::unique_ptr<rt::Run> run = rt::Run::start(model.model, seed, perceiver, diagnostics);
        py::object out = run ? py::cast(RunRef{std::move(run)}) : py::none();
        return py::make_tuple(out, diagnosticsToPy(diagnostics));
      },
      py::arg("model"), py::arg("seed") = 0, py::arg("perceiver") = "",
      "Starts a run of a model: (Run or None, diagnostics).");
}

}  // namespace

void bindRuntime(py::module_& m) {
  bindModel(m);
  bindRun(m);
}

}  // namespace somod::python
