// Downstream use of somod::formats alone: load a sample object, validate it, print a
// behaviour, write it back.
#include <iostream>

#include "somod/formats/behaviour_text.h"
#include "somod/formats/io.h"
#include "somod/formats/validator.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer_formats SAMPLES_DIR\n";
    return 2;
  }
  namespace f = somod::formats;
  const std::string path = std::string(argv[1]) + "/objects/door.smobj";
  const f::ObjectRead read = f::readObjectFile(path);
  for (const f::Diagnostic& d : read.diagnostics.items())
    std::cerr << f::formatDiagnostic(d) << "\n";
  if (!read.ok()) return 1;
  const f::Diagnostics problems = f::validateObject(*read.object);
  if (problems.hasErrors()) return 1;
  const f::Behaviour* open = read.object->findBehaviour("open");
  if (open == nullptr) return 1;
  std::cout << f::printBehaviour(*open);
  const f::ObjectRead again = f::readObjectText(f::writeObject(*read.object), path);
  if (!again.ok() || *again.object != *read.object) return 1;
  std::cout << "consumer_formats: " << read.object->parts.size() << " parts, round trip equal\n";
  return 0;
}
