// k nearest neighbours on OpenCV's KNearest: a baseline. Confidence is the share of the k
// neighbours that agree.
#include <opencv2/ml.hpp>

#include "classifier_impl.h"

namespace somod::runtime {

namespace {

class Knn : public Classifier {
 public:
  std::string kind() const override { return "knn"; }

  std::string train(const cv::Mat& samples, const std::vector<int>& labels, int classes,
                    const ClassifierOptions& options) override {
    (void)classes;
    k_ = std::max(1, options.k);
    knn_ = cv::ml::KNearest::create();
    knn_->setDefaultK(k_);
    knn_->setIsClassifier(true);
    cv::Mat responses(static_cast<int>(labels.size()), 1, CV_32F);
    for (std::size_t i = 0; i < labels.size(); ++i)
      responses.at<float>(static_cast<int>(i)) = static_cast<float>(labels[i]);
    if (!knn_->train(samples, cv::ml::ROW_SAMPLE, responses))
      return "k nearest neighbours did not train";
    return "";
  }

  Prediction predict(const cv::Mat& sample) const override {
    std::vector<Prediction> out;
    predictRows(sample, out);
    return out[0];
  }

  void predictRows(const cv::Mat& samples, std::vector<Prediction>& out) const override {
    cv::Mat result, neighbours;
    knn_->findNearest(samples, k_, result, neighbours);
    out.resize(static_cast<std::size_t>(samples.rows));
    for (int r = 0; r < samples.rows; ++r) {
      Prediction& p = out[static_cast<std::size_t>(r)];
      p.label = static_cast<int>(result.at<float>(r));
      int agree = 0;
      for (int i = 0; i < neighbours.cols; ++i)
        agree += static_cast<int>(neighbours.at<float>(r, i)) == p.label ? 1 : 0;
      p.confidence = static_cast<double>(agree) / std::max(1, neighbours.cols);
    }
  }

  void write(cv::FileStorage& fs) const override {
    fs << "k" << k_;
    knn_->write(fs);
  }

  std::string read(const cv::FileNode& node, int features, int classes) override {
    // OpenCV trusts what it reads: samples without matching responses crash findNearest()
    // (found by the model_loader fuzzer), so check them before handing them over.
    cv::Mat samples, responses;
    node["samples"] >> samples;
    node["responses"] >> responses;
    if (samples.empty() || samples.type() != CV_32F || responses.type() != CV_32F ||
        responses.total() != static_cast<std::size_t>(samples.rows))
      return "the neighbours in the file are damaged: " + std::to_string(samples.rows) +
             " samples but " + std::to_string(responses.total()) + " responses";
    if (!allFinite(samples)) return std::string("the neighbours hold ") + kNotFinite;
    for (std::size_t i = 0; i < responses.total(); ++i) {
      const float label = responses.ptr<float>()[i];
      if (!(label >= 0.0f && label < static_cast<float>(classes)))
        return "the neighbours in the file name a class outside the model's " +
               std::to_string(classes);
    }
    k_ = static_cast<int>(node["k"]);
    knn_ = cv::ml::KNearest::create();
    knn_->read(node);
    if (k_ < 1 || !knn_->isTrained())
      return "the neighbours in the file are not a trained k-nearest-neighbours model";
    if (knn_->getVarCount() != features)
      return "the neighbours have " + std::to_string(knn_->getVarCount()) +
             " features, the model says " + std::to_string(features);
    knn_->setDefaultK(k_);
    return "";
  }

 private:
  cv::Ptr<cv::ml::KNearest> knn_;
  int k_ = 5;
};

}  // namespace

std::unique_ptr<Classifier> makeKnn() {
  return std::make_unique<Knn>();
}

}  // namespace somod::runtime
