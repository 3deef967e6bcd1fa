// Feature extractors: from the region in focus (and its foveal view) to a feature vector.
// They register in one factory with a manifest, so that tools (the modeler, `somod train`)
// can list them without knowing them.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "somod/runtime/export.h"
#include "somod/runtime/perception.h"

namespace somod::runtime {

/// What an extractor is: its name, what it computes, its parameters and its output size.
struct ExtractorManifest {
  std::string name;
  std::string description;
  std::vector<std::pair<std::string, std::string>> parameters;  ///< name, value as text
  int outputSize = 0;
  /// Whether it reads the foveal view after a saccade (true), or the overview retinas as they
  /// are (false: the look casts no ray beyond the two overview retinas, as in the paper).
  bool foveal = true;
  /// With foveal: the foveal view it is made for, columns and rows (0: the pipeline's
  /// default, 32 x 48). `somod train` uses it unless --fovea says otherwise.
  int fovealColumns = 0, fovealRows = 0;
};

/// Computes one feature vector per observation. extract() must be safe to call from several
/// threads at once.
class SOMOD_RUNTIME_EXPORT FeatureExtractor {
 public:
  virtual ~FeatureExtractor();
  virtual const ExtractorManifest& manifest() const = 0;
  /// Fills out with manifest().outputSize values.
  virtual void extract(const Region& region, const Foveal& fovea,
                       std::vector<float>& out) const = 0;
};

/// The extractor of that name, or null.
SOMOD_RUNTIME_EXPORT std::unique_ptr<FeatureExtractor> makeExtractor(const std::string& name);

/// The manifests of every registered extractor.
SOMOD_RUNTIME_EXPORT std::vector<ExtractorManifest> extractorManifests();

}  // namespace somod::runtime
