// Fuzzes the world reader and the world compiler. The text is read as if it were a file in
// samples/worlds/, so the objects, missions and meshes it names resolve to the samples and
// compiling reaches the cross-file checks. Whatever reads cleanly must survive a save/load
// round trip unchanged, and the second save must be byte-identical.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "somod/formats/io.h"
#include "somod/runtime/compile.h"

using namespace somod;

#ifndef SOMOD_FUZZ_WORLD_PATH
#error "SOMOD_FUZZ_WORLD_PATH names a file in samples/worlds/"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  formats::WorldRead read = formats::readWorldText(text, SOMOD_FUZZ_WORLD_PATH);
  for (const formats::Diagnostic& d : read.diagnostics.items())
    if (d.message.empty()) std::abort();
  if (!read.ok()) return 0;
  const std::string saved = formats::writeWorld(*read.world);
  formats::WorldRead again = formats::readWorldText(saved, SOMOD_FUZZ_WORLD_PATH);
  if (!again.ok() || !(*again.world == *read.world)) std::abort();
  if (formats::writeWorld(*again.world) != saved) std::abort();
  runtime::CompileOptions options;
  options.segments = 8;  // coarse round primitives: the checks, not the meshes, are fuzzed
  const runtime::CompileResult compiled = runtime::compileWorld(*read.world, options);
  if (compiled.model == nullptr && !compiled.diagnostics.hasErrors()) std::abort();
  for (const formats::Diagnostic& d : compiled.diagnostics.items())
    if (d.message.empty()) std::abort();
  return 0;
}
