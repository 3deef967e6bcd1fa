// The multi-layer perceptron trained by back-propagation (the paper's BPNN), on OpenCV's
// ANN_MLP. Resilient propagation is an option. Predictions run a forward pass of their own
// over the trained weights: ANN_MLP::predict() on one row costs several microseconds of
// set-up (buffers, matrix headers, a general matrix product), more than the arithmetic.
#include <opencv2/ml.hpp>

#include <cmath>
#include <limits>

#include "classifier_impl.h"
#include "perception/omp_simd.h"

namespace somod::runtime {

namespace {

// One network.
class Network : public Classifier {
 public:
  std::string kind() const override { return "mlp"; }

  /// The output scores of one normalised sample (sizes()[0] values).
  void scores(const float* sample, std::vector<float>& out) const { forward_.scores(sample, out); }

  std::string train(const cv::Mat& samples, const std::vector<int>& labels, int classes,
                    const ClassifierOptions& options) override {
    if (options.hidden.empty()) return "the MLP needs at least one hidden layer";
    for (const int units : options.hidden)
      if (units < 1) return "a hidden layer of the MLP needs at least one unit";
    cv::theRNG().state = options.seed;  // OpenCV draws initial weights from it
    net_ = cv::ml::ANN_MLP::create();
    std::vector<int> layers{samples.cols};
    layers.insert(layers.end(), options.hidden.begin(), options.hidden.end());
    layers.push_back(classes);
    net_->setLayerSizes(layers);
    net_->setActivationFunction(cv::ml::ANN_MLP::SIGMOID_SYM, 1.0, 1.0);
    if (options.rprop) {
      net_->setTrainMethod(cv::ml::ANN_MLP::RPROP, 0.1, 1e-6);
    } else {
      net_->setTrainMethod(cv::ml::ANN_MLP::BACKPROP, kRate, kMomentum);
    }
    const auto targets = [&](const cv::Mat& rows, const std::vector<int>& of) {
      cv::Mat t = cv::Mat::zeros(rows.rows, classes, CV_32F);
      for (int i = 0; i < rows.rows; ++i) t.at<float>(i, of[static_cast<std::size_t>(i)]) = 1.0f;
      return cv::ml::TrainData::create(rows, cv::ml::ROW_SAMPLE, t);
    };
    if (samples.rows < kHeldAsideFrom) {
      // Too few views to set some aside: OpenCV's own rule, which ends training once the
      // error changes by less than 1e-6 from one epoch to the next.
      net_->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS,
                                             options.iterations, 1e-6));
      if (!net_->train(targets(samples, labels))) return "the network did not train";
      forward_ = MlpForward(*net_, 1.0, 1.0);
      return "";
    }
    // That rule also stops on a plateau of the error, early and far from the best (89.5%
    // after 0.7 s on one set of 300 views per class where 24 s gave 91.7%). Instead: set a
    // tenth of the training views aside, train in rounds, and keep the network of the round
    // that got most of them right; stop when several rounds in a row did no better. (Going
    // back to that network at half the learning rate, down to an eighth, found no better
    // one on 4,000 views per class: the same 98.9%, 25 s longer.)
    cv::Mat fit, check;
    std::vector<int> fitLabels, checkLabels;
    cv::RNG pick(options.seed ^ 0xA51DEULL);
    for (int i = 0; i < samples.rows; ++i) {
      const bool aside = pick.uniform(0.0, 1.0) < 0.1;
      (aside ? check : fit).push_back(samples.row(i));
      (aside ? checkLabels : fitLabels).push_back(labels[static_cast<std::size_t>(i)]);
    }
    const cv::Ptr<cv::ml::TrainData> data = targets(fit, fitLabels);
    const int round = options.rprop ? 50 : 10;
    std::string best;  // the best network so far, as OpenCV writes it
    Score bestScore{std::numeric_limits<int>::max(), 0.0};
    double leastError = std::numeric_limits<double>::infinity();
    int epochs = 0, stale = 0;
    while (epochs < options.iterations && stale < kPatience) {
      const int n = std::min(round, options.iterations - epochs);
      net_->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, n, 0.0));
      if (!net_->train(data, epochs == 0 ? 0 : cv::ml::ANN_MLP::UPDATE_WEIGHTS))
        return "the network did not train";
      epochs += n;
      forward_ = MlpForward(*net_, 1.0, 1.0);
      const Score score = scoreOn(check, checkLabels);
      // Training goes on while either the count or the squared error improves (the count
      // moves in steps and stalls on small sets); the network kept is the best by count.
      ++stale;
      if (score.error < leastError) {
        leastError = score.error;
        stale = 0;
      }
      if (score.better(bestScore)) {
        best = saved();
        bestScore = score;
        stale = 0;
      }
      if (options.progress)
        options.progress("epoch " + std::to_string(epochs) + ": " + std::to_string(score.wrong) +
                         " of " + std::to_string(check.rows) + " set-aside views wrong (best " +
                         std::to_string(bestScore.wrong) + ")");
    }
    cv::FileStorage in(best, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    net_->read(in.root());
    forward_ = MlpForward(*net_, 1.0, 1.0);
    return "";
  }

  Prediction predict(const cv::Mat& sample) const override {
    thread_local std::vector<float> scores;
    forward_.scores(sample.ptr<float>(0), scores);
    return fromScores(scores.data(), static_cast<int>(scores.size()), 4.0);
  }

  bool compareScores(const cv::Mat& sample, std::vector<float>& ours,
                     std::vector<float>& library) const override {
    forward_.scores(sample.ptr<float>(0), ours);
    cv::Mat scores;
    net_->predict(sample, scores);
    library.assign(scores.ptr<float>(0), scores.ptr<float>(0) + scores.cols);
    return true;
  }

  void write(cv::FileStorage& fs) const override { net_->write(fs); }

  std::string read(const cv::FileNode& node, int features, int classes) override {
    // OpenCV trusts what it reads (weights of the wrong size crash or throw in predict()),
    // and a failed read still leaves a non-empty object: check the file, then what it read.
    if (const std::string problem = damage(node); !problem.empty()) return problem;
    net_ = cv::ml::ANN_MLP::create();
    net_->read(node);
    const cv::Mat layers = net_->getLayerSizes();
    if (!net_->isTrained() || layers.total() < 3)
      return "the network in the file is not a trained multi-layer perceptron";
    if (layers.at<int>(0) != features ||
        layers.at<int>(static_cast<int>(layers.total()) - 1) != classes)
      return "the network takes " + std::to_string(layers.at<int>(0)) + " features and gives " +
             std::to_string(layers.at<int>(static_cast<int>(layers.total()) - 1)) +
             " classes, but the model says " + std::to_string(features) + " and " +
             std::to_string(classes);
    const cv::FileNode alpha = node["f_param1"], beta = node["f_param2"];
    if (static_cast<std::string>(node["activation_function"]) != "SIGMOID_SYM" || !alpha.isReal() ||
        !beta.isReal())
      return "the network in the file is not a symmetric-sigmoid perceptron";
    if (!std::isfinite(static_cast<double>(alpha)) || !std::isfinite(static_cast<double>(beta)))
      return std::string("the network's activation has ") + kNotFinite;
    // The input scale, each layer's weights, the output scale and its inverse.
    for (int l = 0; l < static_cast<int>(layers.total()) + 2; ++l)
      if (!allFinite(net_->getWeights(l)))
        return std::string("the network's weights hold ") + kNotFinite;
    forward_ = MlpForward(*net_, static_cast<double>(alpha), static_cast<double>(beta));
    // OpenCV replaces some activation parameters as it reads them (0 by its defaults): the
    // forward pass must give OpenCV's own scores for the network it read, or predictions
    // would change once the model is saved and loaded again (found by the fuzzer).
    if (!sameScoresAsOpenCV(features))
      return "the network's activation parameters (f_param1 " +
             std::to_string(static_cast<double>(alpha)) + ", f_param2 " +
             std::to_string(static_cast<double>(beta)) +
             ") are not the ones OpenCV uses for it (damaged file?)";
    return "";
  }

 private:
  // Whether the forward pass and OpenCV's predict() agree (compareScores) on two probe
  // inputs (all zeros, and 0.5 of alternating sign), within 1e-4 of each score's size.
  bool sameScoresAsOpenCV(int features) const {
    for (const float value : {0.0f, 0.5f}) {
      cv::Mat probe(1, features, CV_32F);
      for (int i = 0; i < features; ++i) probe.at<float>(0, i) = (i % 2 == 0) ? value : -value;
      std::vector<float> ours, library;
      if (!compareScores(probe, ours, library) || ours.size() != library.size()) return false;
      for (std::size_t k = 0; k < ours.size(); ++k)
        if (!(std::abs(ours[k] - library[k]) <= 1e-4f * (1.0f + std::abs(library[k]))))
          return false;
    }
    return true;
  }

  /// Why the network's data cannot be used (layer sizes, weights and scales that do not
  /// match), or empty.
  static std::string damage(const cv::FileNode& node) {
    const cv::FileNode sizes = node["layer_sizes"];
    if (!sizes.isSeq() || sizes.size() < 3 || sizes.size() > 16)
      return "the network in the file has no usable layer sizes";
    std::vector<std::size_t> layer;
    for (const cv::FileNode& v : sizes) {
      const int n = v.isInt() ? static_cast<int>(v) : 0;
      if (n < 1 || n > 100000)
        return "the network in the file has a layer of size " + std::to_string(n);
      layer.push_back(static_cast<std::size_t>(n));
    }
    const auto holds = [&](const char* key, std::size_t values) {
      const cv::FileNode v = node[key];
      return v.isSeq() && v.size() == values;
    };
    const std::size_t last = layer.back();
    if (!holds("input_scale", 2 * layer.front()) || !holds("output_scale", 2 * last) ||
        !holds("inv_output_scale", 2 * last))
      return "the network's input or output scales do not match its layers (damaged file?)";
    const cv::FileNode weights = node["weights"];
    if (!weights.isSeq() || weights.size() != layer.size() - 1)
      return "the network has " + std::to_string(weights.size()) + " weight layers for " +
             std::to_string(layer.size()) + " layers (damaged file?)";
    for (std::size_t i = 1; i < layer.size(); ++i) {
      const cv::FileNode w = weights[static_cast<int>(i - 1)];
      if (!w.isSeq() || w.size() != (layer[i - 1] + 1) * layer[i])
        return "the weights of layer " + std::to_string(i) +
               " do not match its size (damaged file?)";
    }
    return "";
  }

  // How a network does on the views set aside: wrong answers, then the squared error of
  // its scores against the targets (0 and 1).
  struct Score {
    int wrong = 0;
    double error = 0.0;
    bool better(const Score& o) const {
      return wrong < o.wrong || (wrong == o.wrong && error < o.error);
    }
  };
  Score scoreOn(const cv::Mat& rows, const std::vector<int>& of) const {
    Score s;
    std::vector<float> scores;
    for (int i = 0; i < rows.rows; ++i) {
      forward_.scores(rows.ptr<float>(i), scores);
      const int label = of[static_cast<std::size_t>(i)];
      if (fromScores(scores.data(), static_cast<int>(scores.size()), 4.0, false).label != label)
        ++s.wrong;
      for (std::size_t k = 0; k < scores.size(); ++k) {
        const double d = scores[k] - (static_cast<int>(k) == label ? 1.0 : 0.0);
        s.error += d * d;
      }
    }
    return s;
  }
  std::string saved() const {
    cv::FileStorage out(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    net_->write(out);
    return out.releaseAndGetString();
  }

  static constexpr int kHeldAsideFrom = 200;  // training views at least, to set some aside
  static constexpr int kPatience = 8;         // rounds without a better network
  static constexpr double kRate = 0.05, kMomentum = 0.1;  // back-propagation's

  cv::Ptr<cv::ml::ANN_MLP> net_;
  MlpForward forward_;
};

// A committee of networks (ClassifierOptions::committee, or ::members for networks of other
// layers): each trained from its own initial weights on its own tenth of the views set
// aside, their scores averaged. One network is
// written as before; several as a list under "networks".
class Mlp : public Classifier {
 public:
  std::string kind() const override { return "mlp"; }

  std::string train(const cv::Mat& samples, const std::vector<int>& labels, int classes,
                    const ClassifierOptions& options) override {
    const std::vector<std::vector<int>> layouts = mlpLayouts(options);
    const int count = static_cast<int>(layouts.size());
    if (layouts.empty())
      return "a committee of MLPs has 1 to " + std::to_string(kMaxCommittee) + " networks, not " +
             std::to_string(options.members.empty() ? options.committee
                                                    : static_cast<int>(options.members.size()));
    nets_.assign(static_cast<std::size_t>(count), Network());
    for (int i = 0; i < count; ++i) {
      ClassifierOptions one = options;
      one.seed = options.seed + static_cast<std::uint64_t>(i);
      one.hidden = layouts[static_cast<std::size_t>(i)];
      if (count > 1 && options.progress)
        one.progress = [&, i, count](const std::string& how) {
          options.progress("network " + std::to_string(i + 1) + " of " + std::to_string(count) +
                           ", " + how);
        };
      if (std::string e = nets_[static_cast<std::size_t>(i)].train(samples, labels, classes, one);
          !e.empty())
        return e;
    }
    return "";
  }

  Prediction predict(const cv::Mat& sample) const override {
    if (nets_.size() == 1) return nets_.front().predict(sample);
    thread_local std::vector<float> sum, one;
    average(sample.ptr<float>(0), sum, one);
    return fromScores(sum.data(), static_cast<int>(sum.size()), 4.0);
  }

  bool compareScores(const cv::Mat& sample, std::vector<float>& ours,
                     std::vector<float>& library) const override {
    ours.clear();
    library.clear();
    std::vector<float> a, b;
    for (const Network& n : nets_) {
      if (!n.compareScores(sample, a, b) || a.size() != b.size()) return false;
      if (ours.empty()) {
        ours.assign(a.size(), 0.0f);
        library.assign(b.size(), 0.0f);
      }
      if (a.size() != ours.size()) return false;
      for (std::size_t k = 0; k < a.size(); ++k) {
        ours[k] += a[k] / static_cast<float>(nets_.size());
        library[k] += b[k] / static_cast<float>(nets_.size());
      }
    }
    return !nets_.empty();
  }

  void write(cv::FileStorage& fs) const override {
    if (nets_.size() == 1) return nets_.front().write(fs);
    fs << "networks"
       << "[";
    for (const Network& n : nets_) {
      fs << "{";
      n.write(fs);
      fs << "}";
    }
    fs << "]";
  }

  std::string read(const cv::FileNode& node, int features, int classes) override {
    nets_.clear();
    const cv::FileNode list = node["networks"];
    if (list.empty()) {
      nets_.emplace_back();
      return nets_.back().read(node, features, classes);
    }
    if (!list.isSeq() || list.size() < 2 || list.size() > kMaxCommittee)
      return "the committee in the file has no usable list of 2 to " +
             std::to_string(kMaxCommittee) + " networks";
    for (const cv::FileNode& one : list) {
      nets_.emplace_back();
      if (std::string e = nets_.back().read(one, features, classes); !e.empty())
        return "network " + std::to_string(nets_.size()) + " of the committee: " + e;
    }
    return "";
  }

 private:
  // The mean of every network's scores (the same order of sums whatever the thread).
  void average(const float* sample, std::vector<float>& sum, std::vector<float>& one) const {
    sum.clear();
    for (const Network& n : nets_) {
      n.scores(sample, one);
      sum.resize(one.size(), 0.0f);
      for (std::size_t k = 0; k < one.size(); ++k) sum[k] += one[k];
    }
    for (float& v : sum) v /= static_cast<float>(nets_.size());
  }

  std::vector<Network> nets_;
};

}  // namespace

MlpForward::MlpForward(const cv::ml::ANN_MLP& net, double alpha, double beta)
    : alpha_(alpha), beta_(beta) {
  const cv::Mat sizes = net.getLayerSizes();
  const int layers = static_cast<int>(sizes.total());
  for (int l = 0; l < layers; ++l) sizes_.push_back(sizes.at<int>(l));
  // OpenCV keeps the input scale (a, b per input: x * a + b) as "layer" 0, the weights of
  // layer l, (inputs + 1) x outputs with the bias last, as layer l, and the output scale
  // after the last.
  const auto values = [](const cv::Mat& m) {
    cv::Mat d;
    m.convertTo(d, CV_64F);
    d = d.reshape(1, 1).clone();
    return std::vector<double>(d.ptr<double>(0), d.ptr<double>(0) + d.total());
  };
  inputScale_ = values(net.getWeights(0));
  for (int l = 1; l < layers; ++l) weights_.push_back(values(net.getWeights(l)));
  outputScale_ = values(net.getWeights(layers));
}

void MlpForward::scores(const float* x, std::vector<float>& out) const {
  thread_local std::vector<double> a, b;
  if (sizes_.size() < 2) {
    out.clear();
    return;
  }
  const auto n0 = static_cast<std::size_t>(sizes_[0]);
  a.resize(n0);
  for (std::size_t j = 0; j < n0; ++j)
    a[j] = static_cast<double>(x[j]) * inputScale_[2 * j] + inputScale_[2 * j + 1];
  for (std::size_t l = 1; l < sizes_.size(); ++l) {
    const auto in = static_cast<std::size_t>(sizes_[l - 1]),
               outs = static_cast<std::size_t>(sizes_[l]);
    b.assign(outs, 0.0);
    // Row by row of the weights, each sum in the order of the inputs; the inner loop is
    // vectorised across outputs (each output's sum keeps its order, so the result is the
    // same as one output at a time).
    const double* __restrict w = weights_[l - 1].data();
    const double* __restrict from = a.data();
    double* __restrict sum = b.data();
    for (std::size_t j = 0; j < in; ++j) {
      const double v = from[j];
      const double* __restrict row = w + j * outs;
#if SOMOD_OMP_SIMD
#pragma omp simd
#endif
      for (std::size_t k = 0; k < outs; ++k) sum[k] += v * row[k];
    }
    // The symmetric sigmoid as OpenCV computes it: beta (1 - e) / (1 + e), e = exp(-alpha s).
    const double* bias = w + in * outs;
    for (std::size_t k = 0; k < outs; ++k) {
      const double e = std::exp((sum[k] + bias[k]) * -alpha_);
      sum[k] = std::isinf(e) ? -beta_ : beta_ * (1.0 - e) / (1.0 + e);
    }
    std::swap(a, b);
  }
  const std::size_t last = static_cast<std::size_t>(sizes_.back());
  out.resize(last);
  for (std::size_t k = 0; k < last; ++k)
    out[k] = static_cast<float>(a[k] * outputScale_[2 * k] + outputScale_[2 * k + 1]);
}

std::vector<std::vector<int>> mlpLayouts(const ClassifierOptions& options) {
  if (!options.members.empty())
    return static_cast<int>(options.members.size()) <= kMaxCommittee
               ? options.members
               : std::vector<std::vector<int>>{};
  if (options.committee < 1 || options.committee > kMaxCommittee) return {};
  if (options.hidden.empty() && options.committee == 1) return kDefaultMlpLayouts;
  return std::vector<std::vector<int>>(
      static_cast<std::size_t>(options.committee),
      options.hidden.empty() ? std::vector<int>{40} : options.hidden);
}

std::unique_ptr<Classifier> makeMlp() {
  return std::make_unique<Mlp>();
}

Prediction fromScores(const float* scores, int classes, double sharpness, bool probabilities) {
  Prediction p;
  if (classes <= 0) return p;
  int best = 0;
  for (int c = 1; c < classes; ++c)
    if (scores[c] > scores[best]) best = c;
  if (probabilities) p.probabilities.resize(static_cast<std::size_t>(classes));
  double sum = 0;
  for (int c = 0; c < classes; ++c) {
    const double e = std::exp(sharpness * (scores[c] - scores[best]));
    sum += e;
    if (probabilities) p.probabilities[static_cast<std::size_t>(c)] = e;
  }
  for (double& x : p.probabilities) x /= sum;
  p.label = best;
  p.confidence = 1.0 / sum;
  return p;
}

}  // namespace somod::runtime
