// Missions: the paper's global plan script. A mission is a list of prioritised tasks for
// one agent; each task is a sequence of steps (find an object of a class, use one of its
// behaviours, go to a place, wait). Written in the textual syntax of
// docs/mission-language.md, parsed with the same lexer as behaviours.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "somod/formats/behaviour.h"
#include "somod/formats/diagnostics.h"
#include "somod/formats/export.h"

namespace somod::formats {

/// One step of a task.
struct MissionStep {
  enum class Kind { Find, Use, Goto, Wait, Comment };
  Kind kind = Kind::Comment;
  std::string className;          ///< Find: semantic class of the object sought
  std::string tag;                ///< Find: the object must carry this tag (optional)
  std::optional<double> within;   ///< Find: search radius, metres
  std::optional<double> timeout;  ///< Find, Use, Goto: give up after this many seconds
  std::string behaviour;          ///< Use: behaviour of the object found by the last Find
  std::string place;              ///< Goto: a named place of the world, or
  std::optional<Vec3> point;      ///< Goto: x, y in metres (z ignored)
  std::optional<double> heading;  ///< Goto with a point: final heading, radians
  double seconds = 0.0;           ///< Wait
  std::string comment;            ///< Comment: text; others: trailing comment
  Span span;

  /// Structural equality (spans ignored).
  SOMOD_FORMATS_EXPORT bool operator==(const MissionStep& o) const;
};

/// What happens to a task when a more important one preempts it.
enum class PreemptPolicy { Resume, Abandon };

/// MissionTask::repeat of a task that starts again every time it completes.
inline constexpr int kRepeatForever = 0;

/// A task: steps run in order; priority decides preemption.
struct MissionTask {
  std::string name;
  int priority = 0;  ///< higher is more important
  PreemptPolicy onPreempt = PreemptPolicy::Resume;
  int repeat = 1;  ///< times the task runs, >= 1; kRepeatForever: again and again
  std::vector<MissionStep> steps;
  std::vector<std::string> comments;  ///< comment lines just before the task
  std::string comment;                ///< trailing comment of the task line
  Span span;

  /// Structural equality (spans ignored).
  SOMOD_FORMATS_EXPORT bool operator==(const MissionTask& o) const;
};

/// A mission: a name and its tasks.
struct Mission {
  std::string name;
  std::vector<MissionTask> tasks;
  std::vector<std::string> headerComments;    ///< comment lines before "mission"
  std::vector<std::string> trailingComments;  ///< comment lines after the last task
  Span span;

  /// Structural equality (spans ignored).
  SOMOD_FORMATS_EXPORT bool operator==(const Mission& o) const;
};

/// A parsed mission and what the parser found.
struct MissionParse {
  Mission mission;
  Diagnostics diagnostics;
  bool ok() const { return !diagnostics.hasErrors(); }
};

/// Parses a mission text; file names the text in diagnostics.
SOMOD_FORMATS_EXPORT MissionParse parseMission(std::string_view text, const std::string& file = "");
/// Reads and parses a mission file (size-limited; unreadable files give a diagnostic).
SOMOD_FORMATS_EXPORT MissionParse readMissionFile(const std::string& path);
/// Prints a mission in canonical form; parseMission(printMission(m)) == m.
SOMOD_FORMATS_EXPORT std::string printMission(const Mission& mission);

}  // namespace somod::formats
