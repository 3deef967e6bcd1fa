// A self-organising map (Kohonen), the paper's other classifier: a grid of units trained on
// the features without labels, then each unit labelled by the samples it wins. A sample's
// class is that of its best-matching unit; confidence is the unit's purity, lowered when the
// sample is farther from it than the training samples were.
#include <cmath>
#include <numeric>

#include "classifier_impl.h"
#include "somod/runtime/random.h"

namespace somod::runtime {

namespace {

class Som : public Classifier {
 public:
  std::string kind() const override { return "som"; }

  std::string train(const cv::Mat& samples, const std::vector<int>& labels, int classes,
                    const ClassifierOptions& options) override {
    side_ = std::max(2, options.somSide);
    const int units = side_ * side_, n = samples.rows;
    if (n == 0) return "no samples";
    Rng rng(options.seed);
    weights_ = cv::Mat(units, samples.cols, CV_32F);
    for (int u = 0; u < units; ++u)
      samples.row(static_cast<int>(rng.next() % static_cast<std::uint64_t>(n)))
          .copyTo(weights_.row(u));
    const int epochs = std::max(1, std::min(options.iterations, 60));
    std::vector<int> order(static_cast<std::size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    const double radius0 = 0.5 * side_, steps = static_cast<double>(epochs) * n;
    double step = 0;
    for (int e = 0; e < epochs; ++e) {
      for (int i = n - 1; i > 0; --i)
        std::swap(order[static_cast<std::size_t>(i)],
                  order[rng.next() % static_cast<std::uint64_t>(i + 1)]);
      for (int i : order) {
        const double t = step++ / steps;
        const double rate = 0.5 * (1 - t) + 0.01, radius = radius0 * (1 - t) + 0.5;
        const cv::Mat x = samples.row(i);
        const int b = best(x).first;
        const int bx = b % side_, by = b / side_;
        const int reach = static_cast<int>(std::ceil(2.5 * radius));
        for (int y = std::max(0, by - reach); y <= std::min(side_ - 1, by + reach); ++y)
          for (int xx = std::max(0, bx - reach); xx <= std::min(side_ - 1, bx + reach); ++xx) {
            const double d2 = (xx - bx) * (xx - bx) + (y - by) * (y - by);
            const double h = rate * std::exp(-d2 / (2 * radius * radius));
            cv::Mat w = weights_.row(y * side_ + xx);
            w += h * (x - w);
          }
      }
    }
    // Label each unit by majority of the samples it wins; unused units take a neighbour's.
    std::vector<std::vector<int>> votes(static_cast<std::size_t>(units),
                                        std::vector<int>(static_cast<std::size_t>(classes), 0));
    std::vector<double> distances;
    for (int i = 0; i < n; ++i) {
      const auto [u, d] = best(samples.row(i));
      ++votes[static_cast<std::size_t>(u)]
             [static_cast<std::size_t>(labels[static_cast<std::size_t>(i)])];
      distances.push_back(d);
    }
    std::nth_element(distances.begin(),
                     distances.begin() + static_cast<std::ptrdiff_t>(distances.size() * 9 / 10),
                     distances.end());
    typical_ = std::max(distances[distances.size() * 9 / 10], 1e-6);
    labels_.assign(static_cast<std::size_t>(units), -1);
    purity_.assign(static_cast<std::size_t>(units), 0.0);
    for (int u = 0; u < units; ++u) {
      const auto& v = votes[static_cast<std::size_t>(u)];
      const int total = std::accumulate(v.begin(), v.end(), 0);
      if (total == 0) continue;
      const auto top = std::max_element(v.begin(), v.end());
      labels_[static_cast<std::size_t>(u)] = static_cast<int>(top - v.begin());
      purity_[static_cast<std::size_t>(u)] = static_cast<double>(*top) / total;
    }
    for (int u = 0; u < units; ++u) {
      if (labels_[static_cast<std::size_t>(u)] >= 0) continue;
      double nearest = 1e18;
      for (int o = 0; o < units; ++o) {
        if (votes[static_cast<std::size_t>(o)] ==
            std::vector<int>(static_cast<std::size_t>(classes), 0))
          continue;
        const double d = cv::norm(weights_.row(u), weights_.row(o));
        if (d < nearest) {
          nearest = d;
          labels_[static_cast<std::size_t>(u)] = labels_[static_cast<std::size_t>(o)];
          purity_[static_cast<std::size_t>(u)] = 0.5 * purity_[static_cast<std::size_t>(o)];
        }
      }
    }
    return "";
  }

  Prediction predict(const cv::Mat& sample) const override {
    const auto [u, d] = best(sample);
    Prediction p;
    p.label = labels_[static_cast<std::size_t>(u)];
    p.confidence =
        purity_[static_cast<std::size_t>(u)] * std::exp(-std::max(0.0, d - typical_) / typical_);
    return p;
  }

  void write(cv::FileStorage& fs) const override {
    fs << "side" << side_ << "weights" << weights_ << "labels" << labels_ << "purity" << purity_
       << "typical" << typical_;
  }

  std::string read(const cv::FileNode& node, int features, int classes) override {
    side_ = static_cast<int>(node["side"]);
    node["weights"] >> weights_;
    node["labels"] >> labels_;
    node["purity"] >> purity_;
    typical_ = static_cast<double>(node["typical"]);
    const std::size_t units =
        static_cast<std::size_t>(side_) * static_cast<std::size_t>(std::max(side_, 0));
    if (side_ < 2 || weights_.type() != CV_32F || weights_.rows != static_cast<int>(units) ||
        labels_.size() != units || purity_.size() != units || !(typical_ > 0))
      return "the map in the file is not a trained self-organising map";
    if (weights_.cols != features)
      return "the map's units have " + std::to_string(weights_.cols) +
             " features, the model says " + std::to_string(features);
    for (int l : labels_)
      if (l < 0 || l >= classes) return "a unit of the map has a class the model does not list";
    if (!allFinite(weights_) || !allFinite(cv::Mat(purity_)) || !std::isfinite(typical_))
      return std::string("the map holds ") + kNotFinite;
    return "";
  }

 private:
  std::pair<int, double> best(const cv::Mat& x) const {
    int bestUnit = 0;
    double bestDistance = 1e300;
    for (int u = 0; u < weights_.rows; ++u) {
      const double d = cv::norm(x, weights_.row(u), cv::NORM_L2SQR);
      if (d < bestDistance) {
        bestDistance = d;
        bestUnit = u;
      }
    }
    return {bestUnit, std::sqrt(bestDistance)};
  }

  int side_ = 0;
  cv::Mat weights_;
  std::vector<int> labels_;
  std::vector<double> purity_;
  double typical_ = 1.0;
};

}  // namespace

std::unique_ptr<Classifier> makeSom() {
  return std::make_unique<Som>();
}

}  // namespace somod::runtime
