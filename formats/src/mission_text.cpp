// The parser and printer of the mission language (docs/mission-language.md).
#include "somod/formats/io.h"
#include "somod/formats/mission.h"
#include "somod/formats/suggest.h"
#include "text_lexer.h"

namespace somod::formats {

namespace {

using detail::Tok;
using detail::TokenCursor;

std::optional<MissionStep> parseStep(TokenCursor& in) {
  const detail::Token head = in.peek();
  MissionStep step;
  step.span = {head.line, head.column};
  if (head.kind != Tok::Ident) {
    in.error(head, "expected a step (find, use, goto, wait), found " + detail::describe(head));
    return std::nullopt;
  }
  const std::string word = in.next().text;
  if (word == "find") {
    step.kind = MissionStep::Kind::Find;
    const std::optional<std::string> cls = in.expectName("an object class");
    if (!cls) return std::nullopt;
    step.className = *cls;
    while (!in.atLineEnd()) {
      if (in.acceptWord("tag")) {
        const std::optional<std::string> tag = in.expectName("a tag");
        if (!tag) return std::nullopt;
        step.tag = *tag;
      } else if (in.acceptWord("within")) {
        step.within = in.expectNumber("a radius in metres");
        if (!step.within) return std::nullopt;
      } else if (in.acceptWord("timeout")) {
        step.timeout = in.expectNumber("a timeout in seconds");
        if (!step.timeout) return std::nullopt;
      } else {
        in.error(in.peek(),
                 "expected 'tag', 'within' or 'timeout', found " + detail::describe(in.peek()));
        return std::nullopt;
      }
    }
  } else if (word == "use") {
    step.kind = MissionStep::Kind::Use;
    const std::optional<std::string> b = in.expectName("a behaviour name");
    if (!b) return std::nullopt;
    step.behaviour = *b;
    if (in.acceptWord("timeout")) {
      step.timeout = in.expectNumber("a timeout in seconds");
      if (!step.timeout) return std::nullopt;
    }
  } else if (word == "goto") {
    step.kind = MissionStep::Kind::Goto;
    if (in.peek().kind == Tok::Ident) {
      step.place = in.next().text;
    } else {
      const std::optional<double> x = in.expectNumber("a place name or x y in metres");
      if (!x) return std::nullopt;
      const std::optional<double> y = in.expectNumber("y in metres");
      if (!y) return std::nullopt;
      step.point = Vec3(*x, *y, 0.0);
      if (in.acceptWord("heading")) {
        step.heading = in.expectNumber("a heading in radians");
        if (!step.heading) return std::nullopt;
      }
    }
    if (in.acceptWord("timeout")) {
      step.timeout = in.expectNumber("a timeout in seconds");
      if (!step.timeout) return std::nullopt;
    }
  } else if (word == "wait") {
    step.kind = MissionStep::Kind::Wait;
    const std::optional<double> s = in.expectNumber("seconds");
    if (!s) return std::nullopt;
    step.seconds = *s;
  } else {
    in.error(head, "unknown step '" + word + "'",
             didYouMean(word, {"find", "use", "goto", "wait"}));
    return std::nullopt;
  }
  return step;
}

std::optional<MissionTask> parseTask(TokenCursor& in) {
  const detail::Token head = in.next();  // "task"
  MissionTask task;
  task.span = {head.line, head.column};
  const std::optional<std::string> name = in.expectName("a task name");
  if (!name) return std::nullopt;
  task.name = *name;
  while (!in.atLineEnd()) {
    if (in.acceptWord("priority")) {
      const std::optional<std::int64_t> p = in.expectInteger("an integer priority");
      if (!p) return std::nullopt;
      task.priority = static_cast<int>(*p);
    } else if (in.acceptWord("on_preempt")) {
      if (in.acceptWord("resume")) {
        task.onPreempt = PreemptPolicy::Resume;
      } else if (in.acceptWord("abandon")) {
        task.onPreempt = PreemptPolicy::Abandon;
      } else {
        in.error(in.peek(), "expected 'resume' or 'abandon' after 'on_preempt'");
        return std::nullopt;
      }
    } else if (in.acceptWord("repeat")) {
      if (in.acceptWord("forever")) {
        task.repeat = kRepeatForever;
      } else {
        const detail::Token at = in.peek();
        const std::optional<std::int64_t> n =
            in.expectInteger("a count or 'forever' after 'repeat'");
        if (!n) return std::nullopt;
        if (*n < 1 || *n > 1000000) {
          in.error(at, "a task repeats 1 to 1000000 times (or 'forever')");
          return std::nullopt;
        }
        task.repeat = static_cast<int>(*n);
      }
    } else {
      in.error(in.peek(), "expected 'priority', 'on_preempt' or 'repeat', found " +
                              detail::describe(in.peek()));
      return std::nullopt;
    }
  }
  task.comment = in.endLine("the task header");
  while (true) {
    in.skipNewlines();
    if (in.atEnd() || in.isWord("end") || in.isWord("task")) break;
    if (in.peek().kind == Tok::Comment) {
      MissionStep c;
      c.kind = MissionStep::Kind::Comment;
      c.span = {in.peek().line, in.peek().column};
      c.comment = in.next().text;
      task.steps.push_back(std::move(c));
      continue;
    }
    std::optional<MissionStep> step = parseStep(in);
    if (!step) {
      in.skipLine();
      continue;
    }
    step->comment = in.endLine("the step");
    task.steps.push_back(std::move(*step));
  }
  if (!in.acceptWord("end")) {
    in.error(in.peek(), "missing 'end' of task '" + task.name + "' begun at line " +
                            std::to_string(head.line));
  } else {
    in.endLine("'end'");
  }
  return task;
}

std::string optionalNumber(const char* word, const std::optional<double>& v) {
  return v ? std::string(" ") + word + " " + formatReal(*v) : std::string();
}

std::string commentLine(const std::string& text, const std::string& pad) {
  return pad + (text.empty() ? "#" : "# " + detail::oneLineComment(text)) + "\n";
}

std::string trailing(const std::string& text) {
  return text.empty() ? "" : "  # " + detail::oneLineComment(text);
}

}  // namespace

MissionParse parseMission(std::string_view text, const std::string& file) {
  MissionParse result;
  TokenCursor in(detail::tokenize(text, file, 1, result.diagnostics), file, result.diagnostics);
  Mission& m = result.mission;
  in.skipNewlines();
  while (in.peek().kind == Tok::Comment) {
    m.headerComments.push_back(in.next().text);
    in.skipNewlines();
  }
  if (!in.isWord("mission")) {
    in.error(in.peek(),
             "a mission file starts with 'mission NAME', found " + detail::describe(in.peek()));
    return result;
  }
  const detail::Token head = in.next();
  m.span = {head.line, head.column};
  if (const std::optional<std::string> name = in.expectName("a mission name")) m.name = *name;
  in.endLine("the mission name");
  std::vector<std::string> pending;
  while (true) {
    in.skipNewlines();
    if (in.atEnd()) break;
    if (in.peek().kind == Tok::Comment) {
      pending.push_back(in.next().text);
      continue;
    }
    if (!in.isWord("task")) {
      in.error(in.peek(), "expected 'task', found " + detail::describe(in.peek()));
      in.skipLine();
      continue;
    }
    if (std::optional<MissionTask> task = parseTask(in)) {
      task->comments = std::move(pending);
      pending.clear();
      m.tasks.push_back(std::move(*task));
    } else {
      in.skipLine();
    }
  }
  m.trailingComments = std::move(pending);
  if (m.tasks.empty() && !result.diagnostics.hasErrors())
    in.error(in.peek(), "mission '" + m.name + "' has no tasks");
  return result;
}

MissionParse readMissionFile(const std::string& path) {
  MissionParse result;
  const std::optional<std::string> text =
      readTextFile(path, std::size_t{1} << 20, result.diagnostics);
  if (!text) return result;
  return parseMission(*text, path);
}

std::string printMission(const Mission& m) {
  std::string out;
  for (const std::string& c : m.headerComments) out += commentLine(c, "");
  out += "mission " + m.name + "\n";
  for (const MissionTask& t : m.tasks) {
    out += "\n";
    for (const std::string& c : t.comments) out += commentLine(c, "");
    out += "task " + t.name;
    if (t.priority != 0) out += " priority " + std::to_string(t.priority);
    if (t.onPreempt == PreemptPolicy::Abandon) out += " on_preempt abandon";
    if (t.repeat == kRepeatForever) out += " repeat forever";
    if (t.repeat > 1) out += " repeat " + std::to_string(t.repeat);
    out += trailing(t.comment) + "\n";
    for (const MissionStep& s : t.steps) {
      switch (s.kind) {
        case MissionStep::Kind::Comment:
          out += commentLine(s.comment, "  ");
          continue;
        case MissionStep::Kind::Find:
          out += "  find " + s.className;
          if (!s.tag.empty()) out += " tag " + s.tag;
          out += optionalNumber("within", s.within) + optionalNumber("timeout", s.timeout);
          break;
        case MissionStep::Kind::Use:
          out += "  use " + s.behaviour + optionalNumber("timeout", s.timeout);
          break;
        case MissionStep::Kind::Goto:
          if (s.point) {
            out += "  goto " + formatReal(s.point->x()) + " " + formatReal(s.point->y()) +
                   optionalNumber("heading", s.heading);
          } else {
            out += "  goto " + s.place;
          }
          out += optionalNumber("timeout", s.timeout);
          break;
        case MissionStep::Kind::Wait:
          out += "  wait " + formatReal(s.seconds);
          break;
      }
      out += trailing(s.comment) + "\n";
    }
    out += "end\n";
  }
  if (!m.trailingComments.empty()) out += "\n";
  for (const std::string& c : m.trailingComments) out += commentLine(c, "");
  return out;
}

bool MissionStep::operator==(const MissionStep& o) const {
  return kind == o.kind && className == o.className && tag == o.tag && within == o.within &&
         timeout == o.timeout && behaviour == o.behaviour && place == o.place && point == o.point &&
         heading == o.heading && seconds == o.seconds && comment == o.comment;
}

bool MissionTask::operator==(const MissionTask& o) const {
  return name == o.name && priority == o.priority && onPreempt == o.onPreempt &&
         repeat == o.repeat && steps == o.steps && comments == o.comments && comment == o.comment;
}

bool Mission::operator==(const Mission& o) const {
  return name == o.name && tasks == o.tasks && headerComments == o.headerComments &&
         trailingComments == o.trailingComments;
}

}  // namespace somod::formats
