// Internal: pieces of compileWorld shared between its files.
#pragma once

#include <string>

#include "somod/formats/mission.h"
#include "somod/runtime/compile.h"

namespace somod::runtime::detail {

/// Reports problems about members of the world file, with line and column when known.
class WorldReporter {
 public:
  WorldReporter(const formats::WorldSpec& world, formats::Diagnostics& out)
      : world_(world), out_(out) {}
  void error(const std::string& pointer, std::string code, std::string message,
             std::string suggestion = "");
  void warning(const std::string& pointer, std::string code, std::string message,
               std::string suggestion = "");
  /// Fills line and column of diagnostics about the world file that lack them.
  void locate(formats::Diagnostics& diagnostics) const;
  formats::Diagnostics& out() { return out_; }

 private:
  void add(formats::Severity severity, const std::string& pointer, std::string code,
           std::string message, std::string suggestion);
  const formats::WorldSpec& world_;
  formats::Diagnostics& out_;
};

/// Compiles an agent's mission against the world; problems go to diagnostics with the
/// mission file's line and column.
std::vector<TaskModel> compileMission(const formats::Mission& mission, const std::string& file,
                                      const Model& model, double defaultRange,
                                      formats::Diagnostics& diagnostics);

/// Reports positions, places, goto points and agent starts that lie inside objects.
void checkReachability(const Model& model, WorldReporter& report);

}  // namespace somod::runtime::detail
