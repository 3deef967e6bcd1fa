// Fuzzes the object reader and validator. Beyond "no crash": whatever loads cleanly must
// survive a save/load round trip unchanged, and the second save must be byte-identical.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "somod/formats/io.h"
#include "somod/formats/validator.h"

using namespace somod::formats;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  ObjectRead read = readObjectText(text, "fuzz.smobj");
  for (const Diagnostic& d : read.diagnostics.items())
    if (d.message.empty()) std::abort();
  if (!read.ok()) return 0;
  ValidateOptions options;
  options.checkFiles = false;
  (void)validateObject(*read.object, options);
  const std::string saved = writeObject(*read.object);
  ObjectRead again = readObjectText(saved, "fuzz.smobj");
  if (!again.ok()) std::abort();
  if (!(*again.object == *read.object)) std::abort();
  if (writeObject(*again.object) != saved) std::abort();
  return 0;
}
