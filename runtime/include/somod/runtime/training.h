// Training perception (the paper's off-line phase, section 6.2): every perceptible class is
// rendered from many viewpoints, distances, orientations and lightings, with noise; the
// looks' features train a classifier; unseen viewpoints test it.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "somod/runtime/classifier.h"
#include "somod/runtime/export.h"
#include "somod/runtime/model.h"

namespace somod::runtime {

/// How training views are made and the classifier trained.
struct TrainingOptions {
  std::string classifier = "mlp";
  PipelineSettings pipeline;   ///< retina size, field of view, extractor...
  int views = 300;             ///< per class
  double noise = 0.02;         ///< retina noise standard deviation
  double testFraction = 0.25;  ///< share of the views held out for testing
  std::uint64_t seed = 1;
  double minDistance = 0.6;  ///< metres from the eyes
  double maxDistance = 3.0;
  double stretch = 1.6;  ///< primitives are stretched by 1/stretch to stretch per axis
  ClassifierOptions classifierOptions;
};

/// One rendered look at one object: its features and class.
struct TrainingView {
  std::vector<float> features;
  int label = -1;
  double distance = 0.0;  ///< metres
};

/// Accuracy on held-out views.
struct Evaluation {
  std::vector<std::string> classes;
  std::size_t samples = 0;
  double accuracy = 0.0;                    ///< in [0, 1]
  std::vector<double> perClass;             ///< accuracy per true class
  std::vector<std::vector<int>> confusion;  ///< [true][predicted]
};

/// What training did.
struct TrainingReport {
  std::vector<std::string> classes;
  std::size_t trainViews = 0, testViews = 0;
  Evaluation test;
  double renderSeconds = 0.0, trainSeconds = 0.0;
};

/// Progress: a fraction in [0, 1] and what is being done.
using Progress = std::function<void(double, const std::string&)>;

/// The classes a set of objects gives (their perceptible class names, sorted, unique).
SOMOD_RUNTIME_EXPORT std::vector<std::string> perceptibleClasses(
    const std::vector<ObjectModel>& objects);

/// The synthetic scenes training looks at: one perceptible object alone, at a random pose on
/// a random support height, lit at random, seen by eyes at a random distance, height and
/// baseline verged on it; primitives also stretched 0.5 to 2 times.
class SOMOD_RUNTIME_EXPORT TrainingScenes {
 public:
  explicit TrainingScenes(const std::vector<ObjectModel>& objects);
  ~TrainingScenes();
  /// The classes views are labelled with (perceptibleClasses of the objects).
  const std::vector<std::string>& classes() const { return classes_; }
  /// View number `view` (of object view % number of perceptible objects) for a seed; label
  /// and distance (metres) of the object are set.
  Look look(int view, const TrainingOptions& options, std::uint64_t seed, int& label,
            double& distance) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<std::string> classes_;
};

/// Renders `views` looks at each perceptible object (random pose, support height, distance,
/// eye height and baseline, lighting; primitives also stretched 0.5 to 2 times), labelled
/// by class index in perceptibleClasses(objects).
SOMOD_RUNTIME_EXPORT std::vector<TrainingView> renderViews(const std::vector<ObjectModel>& objects,
                                                           const TrainingOptions& options,
                                                           int views, std::uint64_t seed,
                                                           const Progress& progress = {});

/// Accuracy of a model on views (labels are indices into `classes`, matched by name).
SOMOD_RUNTIME_EXPORT Evaluation evaluate(const PerceptionModel& model,
                                         const std::vector<std::string>& classes,
                                         const std::vector<TrainingView>& views);

/// Renders, splits, trains and tests. Null (and error set) when it cannot train.
SOMOD_RUNTIME_EXPORT std::unique_ptr<PerceptionModel> trainPerception(
    const std::vector<ObjectModel>& objects, const TrainingOptions& options, TrainingReport& report,
    std::string& error, const Progress& progress = {});

}  // namespace somod::runtime
