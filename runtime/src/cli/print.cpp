// somod print FILE — a readable summary of an object (behaviours in the textual syntax),
// a world, or a mission.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli_common.h"
#include "somod/formats/behaviour_text.h"
#include "somod/formats/io.h"
#include "somod/formats/mission.h"

namespace somod::cli {

namespace {

using formats::formatReal;

std::string num(double x) {
  std::ostringstream s;
  s << std::setprecision(6) << x;
  return s.str();
}

std::string vec(const formats::Vec3& v) {
  return "[" + num(v.x()) + " " + num(v.y()) + " " + num(v.z()) + "]";
}

std::string degrees(double radians) {
  return num(radians * 180.0 / M_PI) + "°";
}

std::string pad(const std::string& s, std::size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

std::string geometry(const formats::Geometry& g) {
  using formats::PrimitiveKind;
  if (g.kind == formats::Geometry::Kind::Mesh)
    return "mesh " + g.mesh + (g.node.empty() ? "" : "#" + g.node);
  switch (g.primitive) {
    case PrimitiveKind::Box:
      return "box " + num(g.size.x()) + " x " + num(g.size.y()) + " x " + num(g.size.z()) + " m";
    case PrimitiveKind::Sphere:
      return "sphere r " + num(g.radius) + " m";
    case PrimitiveKind::Cylinder:
      return "cylinder r " + num(g.radius) + " m, h " + num(g.height) + " m";
    case PrimitiveKind::Cone:
      return "cone r " + num(g.radius) + " m, h " + num(g.height) + " m";
    case PrimitiveKind::Prism:
      return std::to_string(g.sides) + "-sided prism r " + num(g.radius) + " m, h " +
             num(g.height) + " m";
  }
  return "";
}

void printObject(const formats::SmartObject& o, const std::string& path) {
  const formats::Description& d = o.description;
  std::cout << d.name << " (class " << d.className << ")  " << path << "\n";
  if (!d.purpose.empty()) std::cout << "  purpose: " << d.purpose << "\n";
  if (!d.designIntent.empty()) std::cout << "  design intent: " << d.designIntent << "\n";
  if (!d.text.empty()) std::cout << "  " << d.text << "\n";
  if (!d.tags.empty()) {
    std::cout << "  tags:";
    for (const std::string& t : d.tags) std::cout << " " << t;
    std::cout << "\n";
  }
  if (!d.perceptible) std::cout << "  not perceptible\n";
  std::cout << "\nParts (" << o.parts.size() << ")\n";
  for (const formats::Part& p : o.parts) {
    std::cout << "  " << pad(p.name, 14) << pad(geometry(p.geometry), 34) << "at "
              << vec(p.transform.translation);
    if (!p.parent.empty()) std::cout << " in " << p.parent;
    std::cout << ", " << num(p.mass) << " kg\n";
  }
  std::cout << "\nActions (" << o.actions.size() << ")\n";
  for (const formats::Action& a : o.actions) {
    const bool rot = a.type == formats::ActionType::Rotation;
    std::cout << "  " << pad(a.name, 14) << (rot ? "rotates " : "slides ") << a.part
              << (rot ? " about " : " along ") << vec(a.axis) << " through [" << num(a.min) << ", "
              << num(a.max) << "] "
              << (rot ? "rad (" + degrees(a.min) + " to " + degrees(a.max) + ")" : "m") << " at "
              << num(a.speed) << (rot ? " rad/s" : " m/s") << "\n";
  }
  std::cout << "\nCommands (" << o.commands.size() << ")\n";
  for (const formats::Command& c : o.commands) {
    std::cout << "  " << pad(c.name, 14);
    for (const formats::CommandParameter& p : c.parameters)
      std::cout << "(" << p.name << " in [" << num(p.min) << ", " << num(p.max) << "]) ";
    for (std::size_t i = 0; i < c.moves.size(); ++i) {
      const formats::CommandMove& m = c.moves[i];
      std::cout << (i ? ", " : "") << m.action << " -> "
                << (m.toParameter.empty() ? num(m.to.value_or(0)) : m.toParameter);
    }
    if (!c.description.empty()) std::cout << "  — " << c.description;
    std::cout << "\n";
  }
  std::cout << "\nPositions (" << o.positions.size() << ")\n";
  for (const formats::Position& p : o.positions) {
    std::cout << "  " << pad(p.name, 14) << "at " << vec(p.transform.translation) << " facing "
              << degrees(p.transform.rpy.z()) << ", approach " << vec(p.approach) << ", capacity "
              << p.capacity << (p.part.empty() ? "" : ", on " + p.part) << "\n";
  }
  std::cout << "\nGestures (" << o.gestures.size() << ")\n";
  for (const formats::Gesture& g : o.gestures) {
    std::cout << "  " << pad(g.name, 14) << formats::handName(g.hand) << " hand, posture "
              << (g.posture.name.empty() ? std::to_string(g.posture.joints.size()) + " joint angles"
                                         : g.posture.name)
              << ", at " << g.part << " " << vec(g.site) << ", approach " << vec(g.approach)
              << "\n";
  }
  std::cout << "\nVariables (" << o.variables.size() << ")\n";
  for (const formats::Variable& v : o.variables) {
    std::cout << "  " << pad(v.name, 14) << formats::varTypeName(v.type);
    if (!v.values.empty()) {
      std::cout << " {";
      for (std::size_t i = 0; i < v.values.size(); ++i) std::cout << (i ? ", " : "") << v.values[i];
      std::cout << "}";
    }
    if (v.min || v.max)
      std::cout << " in [" << num(v.min.value_or(0)) << ", " << num(v.max.value_or(0)) << "]";
    const bool bare =
        v.type == formats::VarType::Enum && std::holds_alternative<std::string>(v.initial);
    std::cout << " = "
              << (bare ? std::get<std::string>(v.initial) : formats::valueToText(v.initial))
              << "\n";
  }
  std::cout << "\nBehaviours (" << o.behaviours.size() << ")\n";
  for (const formats::Behaviour& b : o.behaviours) {
    std::istringstream text(formats::printBehaviour(b));
    for (std::string line; std::getline(text, line);) std::cout << "  " << line << "\n";
  }
}

void printWorld(const formats::WorldSpec& w, const std::string& path) {
  std::cout << (w.name.empty() ? "world" : w.name) << "  " << path << "\n  time step "
            << num(w.timeStep) << " s, seed " << w.seed << ", " << w.lights.size() << " light(s)\n";
  std::cout << "\nObjects (" << w.objects.size() << ")\n";
  for (const formats::ObjectInstance& o : w.objects)
    std::cout << "  " << pad(o.name, 14) << pad(o.file, 34) << "at " << vec(o.pose.translation)
              << "\n";
  std::cout << "\nAgents (" << w.agents.size() << ")\n";
  for (const formats::AgentSpec& a : w.agents)
    std::cout << "  " << pad(a.name, 14)
              << pad(a.body.is_string() ? a.body.get<std::string>()
                                        : a.body.value("preset", std::string("custom")),
                     20)
              << "at " << vec(a.pose.translation) << ", " << a.perception.perceiver
              << " perception, mission " << (a.mission.empty() ? "(none)" : a.mission) << "\n";
}

int run(const std::string& path) {
  switch (kindOf(path)) {
    case FileKind::Object: {
      const formats::ObjectRead read = formats::readObjectFile(path);
      printDiagnostics(read.diagnostics);
      if (!read.object) return unreadable(read.diagnostics) ? kUsage : kFailed;
      printObject(*read.object, path);
      return read.diagnostics.hasErrors() ? kFailed : kOk;
    }
    case FileKind::World: {
      const formats::WorldRead read = formats::readWorldFile(path);
      printDiagnostics(read.diagnostics);
      if (!read.world) return unreadable(read.diagnostics) ? kUsage : kFailed;
      printWorld(*read.world, path);
      return read.diagnostics.hasErrors() ? kFailed : kOk;
    }
    case FileKind::Mission: {
      const formats::MissionParse parse = formats::readMissionFile(path);
      printDiagnostics(parse.diagnostics);
      if (!parse.ok()) return unreadable(parse.diagnostics) ? kUsage : kFailed;
      std::cout << formats::printMission(parse.mission);
      return kOk;
    }
    case FileKind::Unknown:
      break;
  }
  std::cerr << path << ": not a somod file: expected .smobj, .world.json or .mission\n";
  return kUsage;
}

}  // namespace

void addPrint(CLI::App& app, int* exitCode) {
  auto path = std::make_shared<std::string>();
  CLI::App* cmd =
      app.add_subcommand("print", "Print a readable summary of an object, world or mission");
  cmd->add_option("file", *path, "File to print")->required();
  cmd->callback([path, exitCode] { *exitCode = run(*path); });
}

}  // namespace somod::cli
