// Fuzzes the mission parser. Whatever parses cleanly must print in canonical form to text that
// parses back to the same mission, and printing that again gives the same text; every
// diagnostic has a message and a position inside the text.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "somod/formats/mission.h"

using namespace somod::formats;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  MissionParse m = parseMission(text, "fuzz.mission");
  int lines = 1;
  for (char c : text)
    if (c == '\n' || c == '\r') ++lines;  // an upper bound whatever the line endings
  for (const Diagnostic& d : m.diagnostics.items())
    if (d.message.empty() || d.line < 0 || d.line > lines + 1) std::abort();
  if (!m.ok()) return 0;
  const std::string printed = printMission(m.mission);
  MissionParse again = parseMission(printed, "fuzz.mission");
  if (!again.ok() || !(again.mission == m.mission)) std::abort();
  if (printMission(again.mission) != printed) std::abort();
  return 0;
}
