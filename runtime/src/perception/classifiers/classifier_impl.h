// Internal: the classifier interface every kind implements, and the factory.
#pragma once

#include <opencv2/core.hpp>

#include <memory>
#include <string>
#include <vector>

#include "somod/runtime/classifier.h"

namespace cv::ml {
class ANN_MLP;
}

namespace somod::runtime {

/// One classifier kind. Samples are normalised features, one per row (CV_32F).
class Classifier {
 public:
  virtual ~Classifier() = default;
  virtual std::string kind() const = 0;
  /// Trains; returns an error message or "".
  virtual std::string train(const cv::Mat& samples, const std::vector<int>& labels, int classes,
                            const ClassifierOptions& options) = 0;
  /// Scores of each class for one sample (1 x features); thread-safe.
  virtual Prediction predict(const cv::Mat& sample) const = 0;
  /// Predictions for many samples (one per row); kinds that can answer a batch in one call
  /// override it. Thread-safe.
  virtual void predictRows(const cv::Mat& samples, std::vector<Prediction>& out) const {
    out.resize(static_cast<std::size_t>(samples.rows));
    for (int r = 0; r < samples.rows; ++r)
      out[static_cast<std::size_t>(r)] = predict(samples.row(r));
  }
  /// Class scores of one sample computed by the classifier and by its library, when they
  /// differ in how (see PerceptionModel::compareScores); false otherwise.
  virtual bool compareScores(const cv::Mat& sample, std::vector<float>& ours,
                             std::vector<float>& library) const {
    (void)sample;
    (void)ours;
    (void)library;
    return false;
  }
  /// Writes itself under the current FileStorage node.
  virtual void write(cv::FileStorage& fs) const = 0;
  /// Reads itself from a node; returns an error message or "" (sizes are checked).
  virtual std::string read(const cv::FileNode& node, int features, int classes) = 0;
};

/// The forward pass of a trained OpenCV multi-layer perceptron with the symmetric sigmoid
/// (alpha, beta its parameters): input scaling, each layer, output scaling, in doubles, with
/// no allocation once a thread has run it.
class MlpForward {
 public:
  MlpForward() = default;
  MlpForward(const cv::ml::ANN_MLP& net, double alpha, double beta);
  /// The output layer's scores for one input of sizes()[0] values.
  void scores(const float* input, std::vector<float>& out) const;

 private:
  std::vector<int> sizes_;
  std::vector<double> inputScale_;            // (a, b) per input
  std::vector<std::vector<double>> weights_;  // per layer, (inputs + 1) x outputs, bias last
  std::vector<double> outputScale_;           // (a, b) per output
  double alpha_ = 1.0, beta_ = 1.0;
};

/// Whether every number of a matrix or a list is finite (no NaN, no infinity): a model file
/// may say ".Nan", ".Inf" or 1e999, and predictions from such numbers are noise.
inline bool allFinite(const cv::Mat& m) {
  return m.empty() || cv::checkRange(m, true);
}
inline bool allFinite(const std::vector<float>& v) {
  return allFinite(cv::Mat(1, static_cast<int>(v.size()), CV_32F, const_cast<float*>(v.data())));
}
inline constexpr const char* kNotFinite =
    "a number that is not finite (.Nan, .Inf or out of range)";

/// A new, untrained classifier of a kind, or null for an unknown kind.
std::unique_ptr<Classifier> makeClassifier(const std::string& kind);

/// Turns class scores into a prediction: the best class, confidence by a softmax (and the
/// softmax of every class, unless `probabilities` is false: training's error counts).
Prediction fromScores(const float* scores, int classes, double sharpness,
                      bool probabilities = true);

}  // namespace somod::runtime
