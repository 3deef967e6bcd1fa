// The C API's handles. Each owns its C++ value and the info structs it hands out; the
// strings in those structs point into the value or into the handle's own text store.
#pragma once

#include <array>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "somod/formats/diagnostics.h"
#include "somod/formats/object.h"
#include "somod/formats/world.h"
#include "somod/runtime/run.h"
#include "somod/somod_c.h"

namespace somod::c {

/// Strings made for the caller (printed texts, names); references stay valid as it grows.
class TextStore {
 public:
  /// Keeps a copy of text and returns its C string.
  const char* keep(std::string text) { return texts_.emplace_back(std::move(text)).c_str(); }

 private:
  std::deque<std::string> texts_;
};

/// A transform in C form.
somod_transform toC(const formats::Transform& t);
/// A value in C form; the string points into value.
somod_value toC(const formats::Value& value);
/// A hand in C form.
somod_hand toC(formats::Hand hand);
/// Copies an Eigen vector into a C array.
void copy3(const Eigen::Vector3d& v, double out[3]);

/// The infos of one behaviour's instructions.
struct InstructionInfos {
  std::vector<somod_instruction> items;
  std::vector<std::vector<const char*>> argumentNames;
  std::vector<std::vector<double>> argumentValues;
};

/// Every info struct of one object, built once when the handle is made.
struct ObjectInfos {
  somod_description description{};
  std::vector<const char*> tags;
  std::vector<somod_part> parts;
  std::vector<somod_action> actions;
  std::vector<somod_command> commands;
  std::vector<std::vector<somod_command_parameter>> parameters;  ///< per command
  std::vector<std::vector<somod_command_move>> moves;            ///< per command
  std::vector<somod_position> positions;
  std::vector<somod_gesture> gestures;
  std::vector<somod_variable> variables;
  std::vector<std::vector<const char*>> variableValues;  ///< per variable
  std::vector<somod_behaviour> behaviours;
  std::vector<InstructionInfos> instructions;  ///< per behaviour
  TextStore texts;
};

/// Fills infos from an object that will not change or move while infos live.
void buildObjectInfos(const formats::SmartObject& object, ObjectInfos& infos);

/// Makes a diagnostics handle for out (when out is not NULL).
void giveDiagnostics(somod_diagnostics** out, const formats::Diagnostics& diagnostics);
/// The status a read ends with, and the last error it leaves: OK, IO when the file could
/// not be read, INVALID_INPUT when there are errors.
somod_status readStatus(bool produced, const formats::Diagnostics& diagnostics, const char* what);
/// Hands the caller a NUL-terminated copy of text (freed with somod_free).
somod_status giveText(const std::string& text, char** out, size_t* length);
/// The first error's formatted text, for the last error message.
std::string firstError(const formats::Diagnostics& diagnostics);

}  // namespace somod::c

/// A list of diagnostics and their infos.
struct somod_diagnostics {
  somod::formats::Diagnostics source;
  std::vector<somod_diagnostic> items;
  std::vector<std::string> formatted;
};

/// A smart object definition with its infos.
struct somod_object {
  somod::formats::SmartObject object;
  int fileVersion = 0;
  somod::c::ObjectInfos infos;
};

/// A world definition with its infos.
struct somod_world {
  somod::formats::WorldSpec world;
  int fileVersion = 0;
  std::vector<somod_world_object> objects;
  std::vector<somod_world_agent> agents;
  somod::c::TextStore texts;
};

/// A run and the infos of its current state (rebuilt on access, valid until the next step).
struct somod_run {
  std::unique_ptr<somod::runtime::Run> run;
  std::vector<somod::runtime::Event> events;  ///< of the last somod_run_step
  std::vector<somod_event> eventInfos;
  mutable std::vector<somod_agent_state> agents;
  mutable std::vector<std::vector<somod_arm_state>> arms;
  mutable std::vector<std::vector<somod_percept>> percepts;
  std::vector<somod_instance_state> instances;  ///< the unchanging members
  mutable std::vector<std::vector<somod_variable_state>> variables;
  mutable std::vector<std::vector<somod_action_state>> actions;
  mutable std::vector<std::vector<somod_part_pose>> parts;
};
