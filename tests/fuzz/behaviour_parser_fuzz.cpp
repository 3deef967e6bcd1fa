// Fuzzes the behaviour language parsers (behaviours, instruction lists, conditions). Whatever
// parses cleanly must print to text that parses back to the same tree, and printing that tree
// again gives the same text.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "somod/formats/behaviour_text.h"

using namespace somod::formats;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  BehavioursParse b = parseBehaviours(text);
  if (b.ok()) {
    for (const Behaviour& x : b.behaviours) {
      const std::string printed = printBehaviour(x);
      BehavioursParse again = parseBehaviours(printed);
      if (!again.ok() || again.behaviours.size() != 1 || !(again.behaviours[0] == x)) std::abort();
      if (printBehaviour(again.behaviours[0]) != printed) std::abort();
    }
  }
  InstructionsParse i = parseInstructions(text);
  if (i.ok()) {
    const std::string printed = printInstructions(i.instructions);
    InstructionsParse again = parseInstructions(printed);
    if (!again.ok() || !(again.instructions == i.instructions)) std::abort();
  }
  (void)parseCondition(text);
  return 0;
}
