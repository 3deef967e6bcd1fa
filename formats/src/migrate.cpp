// Every upgrade of object files, one version at a time, registered in one table.
#include "somod/formats/migrate.h"

#include "somod/formats/behaviour_text.h"
#include "somod/formats/object.h"

namespace somod::formats {

namespace {

void retarget(Diagnostics& from, Diagnostics& to, const std::string& pointer) {
  for (Diagnostic d : from.items()) {
    d.pointer = pointer;
    d.message = "in the version 1 script: " + d.message;
    to.add(std::move(d));
  }
}

// Version 1 kept each behaviour as text: "when" (a condition) and "script" (instruction
// lines). Version 2 stores the same syntax tree as structured JSON.
void scriptsToStructured(Json& root, Diagnostics& diagnostics) {
  const auto behaviours = root.find("behaviours");
  if (behaviours == root.end() || !behaviours->is_array()) return;
  for (std::size_t i = 0; i < behaviours->size(); ++i) {
    Json& b = (*behaviours)[i];
    if (!b.is_object()) continue;
    const std::string pointer = "/behaviours/" + std::to_string(i);
    if (const auto when = b.find("when"); when != b.end() && when->is_string()) {
      ConditionParse c = parseCondition(when->get<std::string>());
      if (c.ok()) {
        b["precondition"] = conditionToJson(c.condition);
      } else {
        retarget(c.diagnostics, diagnostics, pointer + "/when");
      }
      b.erase("when");
    }
    if (const auto script = b.find("script"); script != b.end() && script->is_string()) {
      InstructionsParse p = parseInstructions(script->get<std::string>());
      if (p.ok()) {
        Json list = Json::array();
        for (const Instruction& in : p.instructions) list.push_back(instructionToJson(in));
        b["instructions"] = std::move(list);
      } else {
        retarget(p.diagnostics, diagnostics, pointer + "/script");
      }
      b.erase("script");
    }
  }
}

}  // namespace

const std::vector<MigrationStep>& objectMigrations() {
  static const std::vector<MigrationStep> steps = {
      {1, "behaviours stored as structured instructions instead of script text",
       scriptsToStructured},
  };
  return steps;
}

bool migrateObjectJson(Json& root, int fromVersion, Diagnostics& diagnostics) {
  int version = fromVersion;
  for (const MigrationStep& step : objectMigrations()) {
    if (step.from != version) continue;
    step.apply(root, diagnostics);
    ++version;
  }
  if (version != kObjectFormatVersion) {
    Diagnostic d;
    d.code = "no-migration";
    d.pointer = "/version";
    d.message = "no migration from version " + std::to_string(fromVersion);
    diagnostics.add(std::move(d));
    return false;
  }
  root["version"] = version;
  return true;
}

}  // namespace somod::formats
