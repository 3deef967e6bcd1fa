// The format library in the _somod extension: reading, writing, validating objects and
// worlds; parsing and printing behaviours. The somod package wraps these (somod/io.py).
#include <pybind11/stl.h>

#include "bindings.h"
#include "convert.h"
#include "somod/formats/behaviour_text.h"
#include "somod/formats/io.h"
#include "somod/formats/validator.h"
#include "somod/runtime/compile.h"

namespace somod::python {

namespace f = somod::formats;

namespace {

py::tuple objectRead(const f::ObjectRead& r) {
  return py::make_tuple(r.object ? objectToPy(*r.object) : py::none(),
                        diagnosticsToPy(r.diagnostics), r.fileVersion);
}

py::tuple worldRead(const f::WorldRead& r) {
  return py::make_tuple(r.world ? worldToPy(*r.world) : py::none(), diagnosticsToPy(r.diagnostics),
                        r.fileVersion);
}

void bindObjects(py::module_& m) {
  m.def(
      "read_object_file",
      [](const std::string& path) { return objectRead(f::readObjectFile(path)); }, py::arg("path"),
      "Reads an object file: (SmartObject or None, diagnostics, file version).");
  m.def(
      "read_object_text",
      [](const std::string& text, const std::string& path) {
        return objectRead(f::readObjectText(text, path));
      },
      py::arg("text"), py::arg("path") = "",
      "Reads an object from text: (SmartObject or None, diagnostics, file version).");
  m.def(
      "write_object", [](py::handle object) { return f::writeObject(objectFromPy(object)); },
      py::arg("object"), "The canonical text of an object.");
  m.def(
      "save_object",
      [](py::handle object, const std::string& path) {
        return diagnosticsToPy(f::saveObject(objectFromPy(object), path));
      },
      py::arg("object"), py::arg("path"),
      "Saves an object canonically and atomically; returns the diagnostics.");
  m.def(
      "validate_object",
      [](py::handle object, bool checkFiles) {
        f::ValidateOptions options;
        options.checkFiles = checkFiles;
        options.postures = &runtime::defaultPostures();
        return diagnosticsToPy(f::validateObject(objectFromPy(object), options));
      },
      py::arg("object"), py::arg("check_files") = true,
      "Validates an object against the default gesture library; returns the diagnostics.");
}

void bindWorlds(py::module_& m) {
  m.def(
      "read_world_file", [](const std::string& path) { return worldRead(f::readWorldFile(path)); },
      py::arg("path"), "Reads a world file: (World or None, diagnostics, file version).");
  m.def(
      "read_world_text",
      [](const std::string& text, const std::string& path) {
        return worldRead(f::readWorldText(text, path));
      },
      py::arg("text"), py::arg("path") = "",
      "Reads a world from text: (World or None, diagnostics, file version).");
  m.def(
      "write_world", [](py::handle world) { return f::writeWorld(worldFromPy(world)); },
      py::arg("world"), "The canonical text of a world.");
  m.def(
      "save_world",
      [](py::handle world, const std::string& path) {
        return diagnosticsToPy(f::saveWorld(worldFromPy(world), path));
      },
      py::arg("world"), py::arg("path"),
      "Saves a world canonically and atomically; returns the diagnostics.");
}

void bindBehaviourText(py::module_& m) {
  m.def(
      "parse_behaviours",
      [](const std::string& text, const std::string& file) {
        const f::BehavioursParse p = f::parseBehaviours(text, file);
        return py::make_tuple(listToPy(p.behaviours, behaviourToPy),
                              diagnosticsToPy(p.diagnostics));
      },
      py::arg("text"), py::arg("file") = "", "Parses behaviour blocks: (behaviours, diagnostics).");
  m.def(
      "parse_instructions",
      [](const std::string& text, const std::string& file, int firstLine) {
        const f::InstructionsParse p = f::parseInstructions(text, file, firstLine);
        return py::make_tuple(listToPy(p.instructions, instructionToPy),
                              diagnosticsToPy(p.diagnostics));
      },
      py::arg("text"), py::arg("file") = "", py::arg("first_line") = 1,
      "Parses instruction lines: (instructions, diagnostics).");
  m.def(
      "parse_condition",
      [](const std::string& text, const std::string& file) {
        const f::ConditionParse p = f::parseCondition(text, file);
        return py::make_tuple(conditionToPy(p.condition), diagnosticsToPy(p.diagnostics));
      },
      py::arg("text"), py::arg("file") = "", "Parses a condition: (condition, diagnostics).");
  m.def(
      "print_behaviour",
      [](py::handle b) { return f::printBehaviour(behaviourFromPy(b, "behaviour")); },
      py::arg("behaviour"), "A behaviour as a \"behaviour ... end\" block.");
  m.def(
      "print_instructions",
      [](py::handle list, int indent) {
        return f::printInstructions(
            listFromPy<f::Instruction>(list, "instructions", instructionFromPy), indent);
      },
      py::arg("instructions"), py::arg("indent") = 0, "Instructions, one per line.");
  m.def(
      "print_instruction",
      [](py::handle in) { return f::printInstruction(instructionFromPy(in, "instruction")); },
      py::arg("instruction"), "One instruction, without indent or newline.");
  m.def(
      "print_condition",
      [](py::handle c) { return f::printCondition(conditionFromPy(c, "condition")); },
      py::arg("condition"), "A condition in the textual syntax.");
}

}  // namespace

void bindFormats(py::module_& m) {
  py::class_<SourceRef>(m, "SourceText",
                        "The text a definition was read from (for diagnostics' lines).")
      .def_property_readonly(
          "text", [](const SourceRef& s) { return s.text ? s.text->text() : std::string(); },
          "The text as read.");
  bindObjects(m);
  bindWorlds(m);
  bindBehaviourText(m);
  m.def(
      "posture_names", [] { return runtime::defaultPostures().names(); },
      "Names of the postures of the default gesture library.");
  m.def("resource_dir", &runtime::resourceDir,
        "The resource folder in use (schema, gesture library, bodies).");
}

}  // namespace somod::python
