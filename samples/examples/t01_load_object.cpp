// t01: load a smart object file with the C++ library and print its eight feature classes.
//
//   t01_load_object samples/objects/door.smobj
//
// Links somod::formats only (Eigen and nlohmann_json come with it).
#include <iostream>

#include "somod/formats/behaviour_text.h"
#include "somod/formats/io.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: t01_load_object FILE.smobj\n";
    return 2;
  }
  namespace f = somod::formats;
  // Readers never throw or print: they return the definition and diagnostics.
  const f::ObjectRead read = f::readObjectFile(argv[1]);
  for (const f::Diagnostic& d : read.diagnostics.items())
    std::cerr << f::formatDiagnostic(d) << "\n";
  if (!read.ok()) return 1;
  const f::SmartObject& object = *read.object;

  std::cout << object.description.name << " (class " << object.description.className << ")\n"
            << "  purpose: " << object.description.purpose << "\n";
  for (const f::Part& p : object.parts)
    std::cout << "  part " << p.name << ": "
              << (p.geometry.kind == f::Geometry::Kind::Mesh
                      ? p.geometry.mesh
                      : f::primitiveName(p.geometry.primitive))
              << ", " << p.mass << " kg\n";
  for (const f::Action& a : object.actions)
    std::cout << "  action " << a.name << " moves " << a.part << " in [" << a.min << ", " << a.max
              << "]\n";
  for (const f::Command& c : object.commands)
    std::cout << "  command " << c.name << ": " << c.moves.size() << " move(s)\n";
  for (const f::Position& p : object.positions)
    std::cout << "  position " << p.name << " for " << p.capacity << " agent(s)\n";
  for (const f::Gesture& g : object.gestures)
    std::cout << "  gesture " << g.name << ": " << f::handName(g.hand) << " hand, posture "
              << g.posture.name << "\n";
  for (const f::Variable& v : object.variables)
    std::cout << "  variable " << v.name << ": " << f::varTypeName(v.type) << " = "
              << f::valueToText(v.initial) << "\n";
  // Behaviours print in the textual syntax of docs/behaviour-language.md.
  for (const f::Behaviour& b : object.behaviours) std::cout << "\n" << f::printBehaviour(b);
  return 0;
}
