// Splitting views, training the classifier, testing it on the views it never saw.
#include <chrono>
#include <numeric>

#include "somod/runtime/training.h"

namespace somod::runtime {

Evaluation evaluate(const PerceptionModel& model, const std::vector<std::string>& classes,
                    const std::vector<TrainingView>& views) {
  Evaluation e;
  e.classes = classes;
  const std::size_t n = classes.size();
  e.confusion.assign(n, std::vector<int>(n + 1, 0));  // the last column counts "unknown"
  std::vector<int> modelIndex(model.classes().size(), -1);
  for (std::size_t c = 0; c < model.classes().size(); ++c)
    for (std::size_t k = 0; k < n; ++k)
      if (model.classes()[c] == classes[k]) modelIndex[c] = static_cast<int>(k);
  std::vector<int> right(n, 0), total(n, 0);
  for (const TrainingView& v : views) {
    if (v.label < 0 || v.label >= static_cast<int>(n)) continue;
    const Prediction p = model.predict(v.features);
    const int predicted = p.label >= 0 ? modelIndex[static_cast<std::size_t>(p.label)] : -1;
    ++total[static_cast<std::size_t>(v.label)];
    ++e.confusion[static_cast<std::size_t>(v.label)]
                 [predicted >= 0 ? static_cast<std::size_t>(predicted) : n];
    if (predicted == v.label) ++right[static_cast<std::size_t>(v.label)];
    ++e.samples;
  }
  e.perClass.resize(n);
  for (std::size_t c = 0; c < n; ++c)
    e.perClass[c] = total[c] ? static_cast<double>(right[c]) / total[c] : 0.0;
  const int correct = std::accumulate(right.begin(), right.end(), 0);
  e.accuracy = e.samples ? static_cast<double>(correct) / static_cast<double>(e.samples) : 0.0;
  return e;
}

std::unique_ptr<PerceptionModel> trainPerception(const std::vector<ObjectModel>& objects,
                                                 const TrainingOptions& options,
                                                 TrainingReport& report, std::string& error,
                                                 const Progress& progress) {
  report = TrainingReport();
  report.classes = perceptibleClasses(objects);
  if (report.classes.empty()) {
    error = "no perceptible object to learn";
    return nullptr;
  }
  if (report.classes.size() < 2) {
    error = "only one perceptible class ('" + report.classes[0] +
            "'): a classifier needs at least two to tell apart";
    return nullptr;
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<TrainingView> views =
      renderViews(objects, options, options.views, options.seed, progress);
  const auto t1 = std::chrono::steady_clock::now();
  report.renderSeconds = std::chrono::duration<double>(t1 - t0).count();
  // Hold out a share of the viewpoints, chosen by the seed: none of them is trained on.
  Rng rng(options.seed ^ 0x5EEDULL);
  std::vector<TrainingView> train, test;
  for (TrainingView& v : views)
    (rng.uniform() < options.testFraction ? test : train).push_back(std::move(v));
  if (train.empty()) {
    error = "no view could be rendered";
    return nullptr;
  }
  const int features = static_cast<int>(train.front().features.size());
  std::vector<float> samples;
  std::vector<int> labels;
  samples.reserve(train.size() * static_cast<std::size_t>(features));
  for (const TrainingView& v : train) {
    samples.insert(samples.end(), v.features.begin(), v.features.end());
    labels.push_back(v.label);
  }
  const std::string doing = "training the " + options.classifier + " classifier";
  if (progress) progress(1.0, doing);
  ClassifierOptions classifierOptions = options.classifierOptions;
  if (progress && !classifierOptions.progress)
    classifierOptions.progress = [&](const std::string& how) { progress(1.0, doing + ", " + how); };
  std::unique_ptr<PerceptionModel> model =
      PerceptionModel::train(options.classifier, report.classes, options.pipeline, samples,
                             features, labels, classifierOptions, error);
  report.trainSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  if (!model) return nullptr;
  report.trainViews = train.size();
  report.testViews = test.size();
  report.test = evaluate(*model, report.classes, test);
  return model;
}

}  // namespace somod::runtime
