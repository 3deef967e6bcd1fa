// Classifiers and trained perception models: from a feature vector to the index of a smart
// object class (the paper's section 4: "any classifier model could be used here").
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "somod/formats/diagnostics.h"
#include "somod/runtime/export.h"
#include "somod/runtime/perception.h"

namespace somod::runtime {

/// A class index (into the model's class list, -1 for unknown) and a confidence in [0, 1].
struct Prediction {
  int label = -1;
  double confidence = 0.0;
  /// What the classifier gives each of the model's classes, summing to 1 (the label's is the
  /// confidence, before any minimum made the label -1): the evidence a look adds to a
  /// percept's (perception.md, "Class evidence fused over looks").
  std::vector<double> probabilities;
};

/// What a classifier kind is, for tools to list.
struct ClassifierManifest {
  std::string name;
  std::string description;
  std::vector<std::pair<std::string, std::string>> parameters;  ///< name, default as text
};

/// Every classifier kind: "mlp" (back-propagation, the paper's BPNN), "som" (a labelled
/// Kohonen map), "knn" (k nearest neighbours, a baseline).
SOMOD_RUNTIME_EXPORT std::vector<ClassifierManifest> classifierManifests();

/// The most networks an MLP committee may have.
inline constexpr int kMaxCommittee = 8;

/// The MLP's default: two networks, one of 40 hidden units and one of 60 and 30, their scores
/// averaged. On 4,000 views per class of the five primitives (sigma 0.02) it is right on 99.06
/// to 99.44% of the held-out views over nine seeds, where one network of 40 is on 98.67 to
/// 99.38%, at about twice the training and prediction time.
inline const std::vector<std::vector<int>> kDefaultMlpLayouts = {{40}, {60, 30}};

/// Training choices; each kind reads the ones it knows.
struct ClassifierOptions {
  /// mlp: units of each hidden layer, input side first. Empty (the default): a committee of
  /// one network of 40 units and one of 60 and 30 (kDefaultMlpLayouts), or, with a committee
  /// of several, networks of 40 units.
  std::vector<int> hidden;
  int iterations = 2000;  ///< mlp: epochs at most; som: epochs
  bool rprop = false;     ///< mlp: resilient propagation instead of plain back-propagation
  /// mlp: networks trained, each from its own initial weights (seed, seed + 1, ...) and its
  /// own tenth of the views set aside, whose scores are averaged (1 to kMaxCommittee).
  int committee = 1;
  /// mlp: a committee of mixed layouts, the hidden layers of each of its networks (network i
  /// from seed + i); when given, it replaces `hidden` and `committee`.
  std::vector<std::vector<int>> members;
  int somSide = 14;  ///< som: the map is side x side units
  int k = 5;         ///< knn: neighbours
  std::uint64_t seed = 1;
  /// mlp: told after each round of training how the network does (may be empty).
  std::function<void(const std::string&)> progress;
};

/// The hidden layers of each network of an MLP trained with these options (input side first):
/// the members given, else `committee` networks of `hidden`, else kDefaultMlpLayouts (networks
/// of 40 units when a committee of several is asked for). Empty when the committee's size is
/// not 1 to kMaxCommittee.
SOMOD_RUNTIME_EXPORT std::vector<std::vector<int>> mlpLayouts(const ClassifierOptions& options);

class Classifier;

/// A trained model: the classifier, the classes it tells apart, the perception settings and
/// feature normalisation it was trained with. predict() is safe to call from many threads.
class SOMOD_RUNTIME_EXPORT PerceptionModel {
 public:
  PerceptionModel();
  ~PerceptionModel();
  PerceptionModel(PerceptionModel&&) noexcept;
  PerceptionModel& operator=(PerceptionModel&&) noexcept;

  /// Trains a classifier of `kind` on samples (row-major, featureCount per sample).
  static std::unique_ptr<PerceptionModel> train(
      const std::string& kind, std::vector<std::string> classes, const PipelineSettings& pipeline,
      const std::vector<float>& samples, int featureCount, const std::vector<int>& labels,
      const ClassifierOptions& options, std::string& error);
  /// Reads a model file; null with a diagnostic (file and reason) when it cannot be used.
  static std::unique_ptr<PerceptionModel> load(const std::string& path, formats::Diagnostics& out);
  /// Writes the model (OpenCV FileStorage, YAML) atomically.
  formats::Diagnostics save(const std::string& path) const;

  /// The class (or -1) and confidence for one feature vector; a confidence below minimum
  /// gives -1 ("unknown").
  Prediction predict(const std::vector<float>& features, double minimum = 0.0) const;
  /// predict() for `count` feature vectors laid end to end in one call (one OpenCV call for
  /// the kinds that take a batch).
  std::vector<Prediction> predictBatch(const std::vector<float>& features, int count,
                                       double minimum = 0.0) const;

  /// The class scores of one feature vector two ways, the way predict() computes them and
  /// the way the classifier's library (OpenCV) does, so that a test can check that they
  /// agree; false for kinds that do not compute scores of their own.
  bool compareScores(const std::vector<float>& features, std::vector<float>& ours,
                     std::vector<float>& library) const;

  const std::vector<std::string>& classes() const { return classes_; }
  const PipelineSettings& pipeline() const { return pipeline_; }
  const std::string& kind() const { return kind_; }
  int featureCount() const { return static_cast<int>(mean_.size()); }
  /// Free text about how it was trained (views, noise, seed, accuracy), stored in the file.
  std::string notes;

 private:
  std::unique_ptr<Classifier> classifier_;
  std::string kind_;
  std::vector<std::string> classes_;
  PipelineSettings pipeline_;
  std::vector<float> mean_, scale_;
};

}  // namespace somod::runtime
