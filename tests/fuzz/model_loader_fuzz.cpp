// Fuzzes the trained-model loader (OpenCV FileStorage YAML, docs/perception.md). A file that
// loads must be usable: predicting on a feature vector of the size it declares must work and
// give a class it lists (or -1), and saving then loading it again must predict the same.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "somod/runtime/classifier.h"

using namespace somod;

namespace {

std::string scratch(const char* what) {
  return "/tmp/somod-fuzz-model-" + std::to_string(::getpid()) + what;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = scratch(".yml");
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  formats::Diagnostics diagnostics;
  std::unique_ptr<runtime::PerceptionModel> model =
      runtime::PerceptionModel::load(path, diagnostics);
  if (!model) {
    if (!diagnostics.hasErrors()) std::abort();
    for (const formats::Diagnostic& d : diagnostics.items())
      if (d.message.empty()) std::abort();
    return 0;
  }
  const std::vector<float> features(static_cast<std::size_t>(model->featureCount()), 0.25f);
  const runtime::Prediction p = model->predict(features);
  if (p.label < -1 || p.label >= static_cast<int>(model->classes().size())) std::abort();
  const std::string copy = scratch("-copy.yml");
  if (model->save(copy).hasErrors()) std::abort();
  formats::Diagnostics again;
  std::unique_ptr<runtime::PerceptionModel> reloaded = runtime::PerceptionModel::load(copy, again);
  if (!reloaded || reloaded->predict(features).label != p.label) std::abort();
  std::remove(copy.c_str());
  return 0;
}
