// Trained perception models: classes, pipeline settings, feature normalisation and the
// classifier, in one OpenCV FileStorage file. Loading checks everything it reads: OpenCV
// readers happily return half-filled objects.
#include <opencv2/core.hpp>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "classifier_impl.h"
#include "somod/formats/io.h"
#include "somod/runtime/features.h"

namespace somod::runtime {

std::unique_ptr<Classifier> makeMlp();
std::unique_ptr<Classifier> makeSom();
std::unique_ptr<Classifier> makeKnn();

namespace {
constexpr int kModelFormat = 1;

// The kinds that give one class and a confidence (kNN's vote, the SOM's purity) say nothing of
// the rest: the remainder is spread evenly over them. A label out of range is left as it is.
void settle(Prediction& p, std::size_t classes, double minimum) {
  const bool known = p.label >= 0 && static_cast<std::size_t>(p.label) < classes;
  if (known && p.probabilities.size() != classes) {
    const double rest = classes > 1 ? (1.0 - p.confidence) / static_cast<double>(classes - 1) : 0;
    p.probabilities.assign(classes, rest);
    p.probabilities[static_cast<std::size_t>(p.label)] = p.confidence;
  }
  if (!known || p.confidence < minimum) p.label = -1;
}

formats::Diagnostic problem(const std::string& path, std::string message) {
  formats::Diagnostic d;
  d.code = "bad-model";
  d.file = path;
  d.message = std::move(message);
  return d;
}
}  // namespace

std::unique_ptr<Classifier> makeClassifier(const std::string& kind) {
  if (kind == "mlp") return makeMlp();
  if (kind == "som") return makeSom();
  if (kind == "knn") return makeKnn();
  return nullptr;
}

std::vector<ClassifierManifest> classifierManifests() {
  return {
      {"mlp",
       "multi-layer perceptron trained by back-propagation (the paper's BPNN); RPROP as an option",
       {{"hidden", "40/60,30"}, {"iterations", "2000"}, {"rprop", "false"}, {"committee", "1"}}},
      {"som",
       "self-organising (Kohonen) map with units labelled by the samples they win",
       {{"side", "14"}, {"epochs", "60"}}},
      {"knn", "k nearest neighbours (a baseline)", {{"k", "5"}}},
  };
}

PerceptionModel::PerceptionModel() = default;
PerceptionModel::~PerceptionModel() = default;
PerceptionModel::PerceptionModel(PerceptionModel&&) noexcept = default;
PerceptionModel& PerceptionModel::operator=(PerceptionModel&&) noexcept = default;

std::unique_ptr<PerceptionModel> PerceptionModel::train(
    const std::string& kind, std::vector<std::string> classes, const PipelineSettings& pipeline,
    const std::vector<float>& samples, int featureCount, const std::vector<int>& labels,
    const ClassifierOptions& options, std::string& error) {
  auto model = std::make_unique<PerceptionModel>();
  model->classifier_ = makeClassifier(kind);
  model->kind_ = kind;
  if (!model->classifier_) {
    error = "unknown classifier '" + kind + "' (mlp, som or knn)";
    return nullptr;
  }
  const int n = static_cast<int>(labels.size());
  if (n == 0 || featureCount <= 0 ||
      samples.size() != static_cast<std::size_t>(n) * static_cast<std::size_t>(featureCount)) {
    error = "no training samples";
    return nullptr;
  }
  cv::Mat data(n, featureCount, CV_32F, const_cast<float*>(samples.data()));
  data = data.clone();
  model->mean_.assign(static_cast<std::size_t>(featureCount), 0.0f);
  model->scale_.assign(static_cast<std::size_t>(featureCount), 1.0f);
  for (int f = 0; f < featureCount; ++f) {
    cv::Scalar m, s;
    cv::meanStdDev(data.col(f), m, s);
    model->mean_[static_cast<std::size_t>(f)] = static_cast<float>(m[0]);
    model->scale_[static_cast<std::size_t>(f)] = static_cast<float>(1.0 / (s[0] + 1e-3));
    data.col(f) = (data.col(f) - m[0]) * model->scale_[static_cast<std::size_t>(f)];
  }
  model->classes_ = std::move(classes);
  model->pipeline_ = pipeline;
  error =
      model->classifier_->train(data, labels, static_cast<int>(model->classes_.size()), options);
  if (!error.empty()) return nullptr;
  return model;
}

Prediction PerceptionModel::predict(const std::vector<float>& features, double minimum) const {
  Prediction p;
  if (!classifier_ || features.size() != mean_.size()) return p;
  // The normalised row in a buffer of this thread: no allocation per prediction.
  thread_local std::vector<float> normalised;
  normalised.resize(features.size());
  for (std::size_t f = 0; f < features.size(); ++f)
    normalised[f] = (features[f] - mean_[f]) * scale_[f];
  p = classifier_->predict(
      cv::Mat(1, static_cast<int>(normalised.size()), CV_32F, normalised.data()));
  settle(p, classes_.size(), minimum);
  return p;
}

bool PerceptionModel::compareScores(const std::vector<float>& features, std::vector<float>& ours,
                                    std::vector<float>& library) const {
  if (!classifier_ || features.size() != mean_.size()) return false;
  cv::Mat row(1, static_cast<int>(features.size()), CV_32F);
  for (std::size_t f = 0; f < features.size(); ++f)
    row.at<float>(0, static_cast<int>(f)) = (features[f] - mean_[f]) * scale_[f];
  return classifier_->compareScores(row, ours, library);
}

std::vector<Prediction> PerceptionModel::predictBatch(const std::vector<float>& features, int count,
                                                      double minimum) const {
  const std::size_t n = mean_.size();
  if (!classifier_ || count <= 0 || features.size() != n * static_cast<std::size_t>(count))
    return std::vector<Prediction>(static_cast<std::size_t>(std::max(count, 0)));
  cv::Mat rows(count, static_cast<int>(n), CV_32F);
  for (int r = 0; r < count; ++r) {
    float* row = rows.ptr<float>(r);
    const float* in = features.data() + static_cast<std::size_t>(r) * n;
    for (std::size_t f = 0; f < n; ++f) row[f] = (in[f] - mean_[f]) * scale_[f];
  }
  std::vector<Prediction> out;
  classifier_->predictRows(rows, out);
  for (Prediction& p : out) settle(p, classes_.size(), minimum);
  return out;
}

formats::Diagnostics PerceptionModel::save(const std::string& path) const {
  formats::Diagnostics out;
  try {
    cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    fs << "somod_model" << kModelFormat << "classifier" << classifier_->kind() << "classes"
       << classes_;
    fs << "pipeline"
       << "{";
    fs << "width" << pipeline_.retina.width << "height" << pipeline_.retina.height
       << "field_of_view" << pipeline_.retina.fieldOfView << "extractor" << pipeline_.extractor
       << "threshold" << pipeline_.threshold << "edge" << pipeline_.edge << "depth_step"
       << pipeline_.depthStep << "foveal_columns" << pipeline_.fovealColumns << "foveal_rows"
       << pipeline_.fovealRows << "scan_half_height" << pipeline_.scanHalfHeight << "foveal_stereo"
       << (pipeline_.fovealStereo ? 1 : 0) << "widen_fovea" << (pipeline_.widenFovea ? 1 : 0);
    fs << "}";
    fs << "feature_mean" << mean_ << "feature_scale" << scale_ << "notes" << notes;
    fs << "classifier_data"
       << "{";
    classifier_->write(fs);
    fs << "}";
    const std::string text = fs.releaseAndGetString();
    out.append(formats::writeFileAtomic(path, text));
  } catch (const cv::Exception& e) {
    out.add(problem(path, std::string("cannot write the model: ") + e.what()));
  }
  return out;
}

namespace {

/// A pipeline flag: 1 or 0, or absent (false: models made before it). False when the key
/// holds anything else, and `flag` is then false too.
bool readFlag(const cv::FileNode& node, bool& flag) {
  const bool known = node.empty() ||
                     (node.isInt() && (static_cast<int>(node) == 0 || static_cast<int>(node) == 1));
  flag = !node.empty() && known && static_cast<int>(node) == 1;
  return known;
}

/// The first YAML tag ("!...") of a line outside quotes that is not !!opencv-matrix, or
/// empty.
std::string strayTag(const std::string& line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote != 0) {
      if (c == '\\' && quote == '"')
        ++i;
      else if (c == quote)
        quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '!' && line.compare(i, 15, "!!opencv-matrix") != 0) {
      return line.substr(i, line.find_first_of(" \t", i) - i);
    } else if (c == '!') {
      i += 14;
    }
  }
  return "";
}

// The shape rules of badShape() for one line whose first non-space is at `first`. A bracket
// opens only a value ("key: [ 1., 2.,"), as OpenCV writes its lists of numbers, and what
// follows up to its closing bracket is numbers: digits, signs, points, letters (".Nan",
// "1e-3"), commas and spaces; no quote, no key, no bracket inside. `opens` tells whether the
// line opens a block for the lines below it: "key:" or "-" alone, or with the value
// "!!opencv-matrix".
std::string lineShape(const std::string& line, std::size_t first, int& flow, bool& opens) {
  opens = false;
  const auto scan = [&](std::size_t from) -> std::string {
    bool quoted = false;
    for (std::size_t k = from; k < line.size(); ++k) {
      const char c = line[k];
      if (flow > 0) {
        if (c == ']' || c == '}') {
          --flow;
        } else if (!std::isalnum(static_cast<unsigned char>(c)) && c != '+' && c != '-' &&
                   c != '.' && c != ',' && c != ' ') {
          return std::string("'") + c + "' inside a list of numbers";
        }
      } else if (quoted && c == '\\') {
        ++k;
      } else if (c == '"') {
        quoted = !quoted;
      } else if (!quoted && (c == '[' || c == '{')) {
        if (k != from) return "a bracket inside a value (a list opens the value)";
        ++flow;
      } else if (!quoted && (c == ']' || c == '}')) {
        return "a closing bracket that closes nothing";
      }
    }
    return quoted ? "a quoted string not closed on its line" : "";
  };
  if (flow > 0) return scan(first);
  const auto identifier = [](char c, bool start) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_' ||
           (!start && std::isdigit(static_cast<unsigned char>(c)));
  };
  // The rest of the line after "-" or "key:" that opens a block below it.
  const auto opensBlock = [&](std::size_t after) {
    return after == line.size() || line.compare(after, std::string::npos, " !!opencv-matrix") == 0;
  };
  if (line[first] == '-') {
    opens = opensBlock(first + 1);
    if (first + 1 == line.size()) return "";
    if (line[first + 1] != ' ' || (first + 2 < line.size() && line[first + 2] == ' '))
      return "a sequence item must be '- value' (one space) or '-'";
    return scan(first + 2);
  }
  if (!identifier(line[first], true)) return "expected 'key: value', '- value' or '-'";
  std::size_t k = first;
  while (k < line.size() && identifier(line[k], false)) ++k;
  if (k == line.size() || line[k] != ':') return "expected ':' after the key";
  opens = opensBlock(k + 1);
  if (k + 1 == line.size()) return "";
  if (line[k + 1] != ' ' || (k + 2 < line.size() && line[k + 2] == ' '))
    return "expected one space after 'key:'";
  return scan(k + 2);
}

/// Why a line (after the header) is not of a shape OpenCV's YAML writer gives, or empty:
/// "key:" or "key: value", "-" or "- value", indented by spaces, or a line inside a flow
/// sequence opened on an earlier line. `flow` carries the brackets still open. Lines outside
/// brackets are indented as the writer indents them: by steps of 3 spaces, at most one step
/// past the last such line (`blockIndent`, which this updates), and past it only when that
/// line opened a block (`opened`: "key:" or "-" alone, or a matrix); the top level is a
/// mapping (keys, no items). OpenCV's reader has hung on lines of other shapes ("-M--",
/// "cols:58") and indentations, so only these reach it.
std::string badShape(const std::string& line, int& flow, std::size_t& blockIndent, bool& opened) {
  const std::size_t first = line.find_first_not_of(' ');
  if (first == std::string::npos) return "";
  const bool block = flow == 0;
  bool opens = false;
  if (std::string bad = lineShape(line, first, flow, opens); !bad.empty()) return bad;
  if (!block) return "";
  if (first % 3 != 0)
    return "an indentation of " + std::to_string(first) + (first == 1 ? " space" : " spaces") +
           " (a model's lines are indented by steps of 3)";
  if (first > blockIndent + 3) return "indented more than one step (3 spaces) past the line above";
  if (first > blockIndent && !opened)
    return "indented past a line that opens nothing (a key with a value, or an item)";
  if (first == 0 && line[0] == '-') return "an item at the top level (a model is a mapping)";
  blockIndent = first;
  opened = opens;
  return "";
}

/// What in a model file OpenCV's YAML reader cannot be trusted with, or empty.
///
/// The model_loader fuzzer found inputs that never return from cv::FileStorage (OpenCV 4.6): a
/// "---" marker with content after it on its line, and control bytes inside a top-level
/// sequence. So only what somod train writes goes to OpenCV: "%YAML:1.0", then "---" alone,
/// then text (no control bytes but tab, CR and LF), and no other "---" line with content.
///
/// A third hang came from a second document after tags OpenCV does not write ("!1;"): only
/// one document, no directive after the header, and no tag but !!opencv-matrix.
/// A fourth and a fifth came from lines of shapes and indentations its writer never gives
/// (badShape()).
///
/// It also found that cv::read() allocates a matrix's rows x cols before it reads a number
/// of it, and reads a size that is not a number ("cols: $98") as anything at all: 8 GiB for
/// a 5 kB file. So every matrix size must be a whole number, and rows x cols numbers must fit
/// in the file's bytes (each number takes at least one); n-dimensional matrices, which somod
/// never writes, are refused.
std::string unsafeYaml(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  const auto bytes = static_cast<unsigned long long>(std::filesystem::file_size(path, ec));
  int number = 0;
  unsigned long long rows = 0;
  int flow = 0;
  std::size_t blockIndent = 0;  // spaces before the last line outside brackets
  bool opened = false;          // whether that line opened a block
  auto at = [&](const std::string& what) { return "line " + std::to_string(number) + ": " + what; };
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (number == 1 && line != "%YAML:1.0") return "line 1: expected '%YAML:1.0'";
    if (number == 2 && line != "---") return "line 2: expected '---'";
    if (line.rfind("---", 0) == 0 && line.find_first_not_of(" \t", 3) != std::string::npos)
      return at("'---' must stand alone on its line");
    if (number > 2 && (line.rfind("---", 0) == 0 || line.rfind("...", 0) == 0))
      return at("a second YAML document; a model is one");
    if (number > 1 && line.rfind('%', 0) == 0) return at("a YAML directive after the header");
    if (const std::string tag = strayTag(line); !tag.empty())
      return at("the YAML tag '" + tag + "' (a model has only !!opencv-matrix)");
    for (const char c : line)
      if (static_cast<unsigned char>(c) < 0x20 && c != '\t')
        return at("a control byte in a text file");
    if (line.find("!!opencv-nd-matrix") != std::string::npos)
      return at("an n-dimensional matrix (somod models have none)");
    if (number > 2)
      if (const std::string bad = badShape(line, flow, blockIndent, opened); !bad.empty())
        return at(bad);
    const std::size_t key = line.find_first_not_of(" \t");
    if (key == std::string::npos) continue;
    const bool isRows = line.compare(key, 5, "rows:") == 0,
               isCols = line.compare(key, 5, "cols:") == 0;
    if (!isRows && !isCols) continue;
    const std::size_t from = line.find_first_not_of(" \t", key + 5);
    const std::size_t to = line.find_last_not_of(" \t");
    const std::string value = from == std::string::npos ? "" : line.substr(from, to + 1 - from);
    if (value.empty() || value.size() > 12 ||
        value.find_first_not_of("0123456789") != std::string::npos)
      return at("a matrix size must be a whole number, not '" + value + "'");
    const unsigned long long n = std::stoull(value);
    if (isRows) {
      rows = n;
    } else if (rows != 0 && n > bytes / rows) {
      return at("a matrix of " + std::to_string(rows) + " x " + std::to_string(n) +
                " numbers cannot be in a file of " + std::to_string(bytes) + " bytes");
    }
  }
  return number < 2 ? "not a somod model file (it is shorter than its header)" : "";
}

}  // namespace

std::unique_ptr<PerceptionModel> PerceptionModel::load(const std::string& path,
                                                       formats::Diagnostics& out) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    out.add(problem(path, "model file does not exist"));
    return nullptr;
  }
  if (std::filesystem::file_size(path, ec) == 0) {
    out.add(problem(path, "model file is empty (retrain it with somod train)"));
    return nullptr;
  }
  if (const std::string unsafe = unsafeYaml(path); !unsafe.empty()) {
    out.add(problem(
        path, "cannot read the model: " + unsafe + " (damaged? retrain it with somod train)"));
    return nullptr;
  }
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) {
      out.add(problem(path, "not an OpenCV FileStorage file"));
      return nullptr;
    }
    if (fs["somod_model"].empty() || static_cast<int>(fs["somod_model"]) != kModelFormat) {
      out.add(problem(
          path, "not a somod perception model (format " + std::to_string(kModelFormat) + ")"));
      return nullptr;
    }
    auto model = std::make_unique<PerceptionModel>();
    const std::string kind = static_cast<std::string>(fs["classifier"]);
    model->classifier_ = makeClassifier(kind);
    model->kind_ = kind;
    if (!model->classifier_) {
      out.add(problem(path, "unknown classifier '" + kind + "'"));
      return nullptr;
    }
    fs["classes"] >> model->classes_;
    const cv::FileNode p = fs["pipeline"];
    PipelineSettings& s = model->pipeline_;
    s.retina.width = static_cast<int>(p["width"]);
    s.retina.height = static_cast<int>(p["height"]);
    s.retina.fieldOfView = static_cast<double>(p["field_of_view"]);
    s.extractor = static_cast<std::string>(p["extractor"]);
    s.threshold = static_cast<double>(p["threshold"]);
    s.edge = static_cast<double>(p["edge"]);
    s.depthStep = static_cast<double>(p["depth_step"]);
    s.fovealColumns = static_cast<int>(p["foveal_columns"]);
    s.fovealRows = static_cast<int>(p["foveal_rows"]);
    s.scanHalfHeight = static_cast<double>(p["scan_half_height"]);
    // Models made before foveal stereo have no such key: their sizes came from the overview.
    // Nor those made before the fine view widened: theirs did not.
    const bool stereoKnown = readFlag(p["foveal_stereo"], s.fovealStereo);
    const bool widenKnown = readFlag(p["widen_fovea"], s.widenFovea);
    fs["feature_mean"] >> model->mean_;
    fs["feature_scale"] >> model->scale_;
    model->notes = static_cast<std::string>(fs["notes"]);
    const std::unique_ptr<FeatureExtractor> extractor = makeExtractor(s.extractor);
    std::string error;
    if (model->classes_.empty()) {
      error = "the model lists no classes";
    } else if (!extractor) {
      error = "unknown feature extractor '" + s.extractor + "'";
    } else if (s.retina.width < 4 || s.retina.height < 1 || !(s.retina.fieldOfView > 0) ||
               s.fovealColumns < 2 || s.fovealRows < 2) {
      error = "the pipeline settings are incomplete";
    } else if (!stereoKnown) {
      error = "the pipeline's foveal_stereo is neither 0 nor 1";
    } else if (!widenKnown) {
      error = "the pipeline's widen_fovea is neither 0 nor 1";
    } else if (!std::isfinite(s.retina.fieldOfView) || !std::isfinite(s.threshold) ||
               !std::isfinite(s.edge) || !std::isfinite(s.depthStep) ||
               !std::isfinite(s.scanHalfHeight)) {
      error = std::string("the pipeline settings hold ") + kNotFinite;
    } else if (!allFinite(model->mean_) || !allFinite(model->scale_)) {
      error = std::string("the feature normalisation holds ") + kNotFinite;
    } else if (model->mean_.size() != static_cast<std::size_t>(extractor->manifest().outputSize) ||
               model->scale_.size() != model->mean_.size()) {
      error = "the feature normalisation has " + std::to_string(model->mean_.size()) +
              " values but '" + s.extractor + "' gives " +
              std::to_string(extractor->manifest().outputSize) + " features (retrain the model)";
    } else {
      error = model->classifier_->read(fs["classifier_data"], static_cast<int>(model->mean_.size()),
                                       static_cast<int>(model->classes_.size()));
    }
    if (!error.empty()) {
      out.add(problem(path, error));
      return nullptr;
    }
    return model;
  } catch (const cv::Exception& e) {
    // OpenCV's message names its own source file; keep what it says about ours.
    std::string what = e.err.empty() ? e.what() : e.err;
    if (e.code == cv::Error::StsBadArg || e.code == cv::Error::StsAssert) {
      what = "not an OpenCV FileStorage file";
    } else if (const std::size_t at = e.msg.find(path + "("); at != std::string::npos) {
      // "...: processX in function 'PATH(LINE): REASON'" -> "line LINE: REASON"
      const std::size_t line = at + path.size() + 1, close = e.msg.find("): ", line);
      if (close != std::string::npos) {
        std::string reason = e.msg.substr(close + 3);
        while (!reason.empty() &&
               (reason.back() == '\'' || std::isspace(static_cast<unsigned char>(reason.back()))))
          reason.pop_back();
        what = "line " + e.msg.substr(line, close - line) + ": " + reason;
      }
    }
    out.add(problem(path, "cannot read the model: " + what +
                              " (damaged or cut short? retrain it with somod train)"));
    return nullptr;
  } catch (const std::exception& e) {
    // OpenCV's parser throws more than cv::Exception on some damaged files (a string length
    // that does not fit: std::length_error; found by the model_loader fuzzer).
    out.add(problem(path, std::string("cannot read the model: ") + e.what() +
                              " (damaged or cut short? retrain it with somod train)"));
    return nullptr;
  }
}

}  // namespace somod::runtime
