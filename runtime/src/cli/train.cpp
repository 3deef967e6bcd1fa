// somod train OBJECT_FILES... --out MODEL — the paper's off-line training phase.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_common.h"
#include "somod/formats/io.h"
#include "somod/runtime/compile.h"
#include "somod/runtime/features.h"
#include "somod/runtime/training.h"

namespace somod::cli {

namespace {

constexpr int kMaxHiddenLayers = 4;  // --hidden 60,30 gives two

struct Options {
  std::vector<std::string> objects;
  std::string out;
  std::string classifier = "mlp";
  std::string retina = "1d";
  int width = 0;
  double fov = 1.0;
  int views = 300;
  double noise = 0.02;
  std::uint64_t seed = 1;
  // The hidden layers: "60,30", or several networks' "40/60,30"; empty: the library's default
  // (runtime::kDefaultMlpLayouts, or networks of 40 with --committee).
  std::string hidden;
  int committee = 1;
  int epochs = 0;  // 0: the classifier's default
  bool rprop = false;
  std::string extractor = "shape_profile";
  double stretch = 1.6;
  std::string fovea;       // COLUMNSxROWS, empty: the pipeline's default
  std::string foveaDepth;  // "stereo" (when empty) or "overview"
  bool json = false;
};

class Bar {
 public:
  void operator()(double fraction, const std::string& what) {
    const int percent = static_cast<int>(100 * fraction);
    const bool tty = ::isatty(STDERR_FILENO) != 0;
    if (percent == last_ && what == stage_) return;
    if (!tty && what == stage_ && percent / 10 == last_ / 10) return;
    last_ = percent;
    stage_ = what;
    const int filled = percent * 30 / 100;
    std::fprintf(stderr, "%s[%s%s] %3d%% %s%s", tty ? "\r" : "",
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(30 - filled), '.').c_str(), percent,
                 what.c_str(), tty ? "   " : "\n");
  }
  ~Bar() {
    if (::isatty(STDERR_FILENO) != 0) std::fprintf(stderr, "\n");
  }

 private:
  int last_ = -1;
  std::string stage_;
};

// The hidden layers of each network in "40", "60,30" or "40/60,30"; why not, or "".
std::string parseLayouts(const std::string& text, std::vector<std::vector<int>>& layouts) {
  layouts.clear();
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('/', start), text.size());
    std::vector<int> layers;
    std::size_t at = start;
    while (at <= end) {
      const std::size_t comma = std::min(text.find(',', at), end);
      const std::string units = text.substr(at, comma - at);
      if (units.empty() || units.find_first_not_of("0123456789") != std::string::npos ||
          units.size() > 4)
        return "expected units of each hidden layer, as 40 or 60,30, or of several networks, "
               "as 40/60,30; got '" +
               text + "'";
      const int n = std::stoi(units);
      if (n < 2 || n > 1000)
        return "a hidden layer of " + units + (n == 1 ? " unit" : " units") + " (each 2 to 1000)";
      layers.push_back(n);
      at = comma + 1;
    }
    if (static_cast<int>(layers.size()) > kMaxHiddenLayers)
      return std::to_string(layers.size()) + " hidden layers in one network (at most " +
             std::to_string(kMaxHiddenLayers) + ")";
    layouts.push_back(layers);
    start = end + 1;
  }
  if (static_cast<int>(layouts.size()) > runtime::kMaxCommittee)
    return std::to_string(layouts.size()) + " networks (at most " +
           std::to_string(runtime::kMaxCommittee) + ")";
  return "";
}

// The columns and rows of the foveal view in "24x32"; why not, or "".
std::string parseFovea(const std::string& text, int& columns, int& rows) {
  char tail = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &columns, &rows, &tail) != 2)
    return "expected COLUMNSxROWS, for example 24x32, got '" + text + "'";
  if (columns < 4 || columns > 256 || rows < 4 || rows > 256)
    return "each of columns and rows must be 4 to 256, got '" + text + "'";
  return "";
}

// The networks' hidden layers as --hidden writes them ("40/60,30"); networks all alike as
// "40, a committee of 3".
std::string layoutText(const std::vector<std::vector<int>>& layouts) {
  const auto one = [](const std::vector<int>& layers) {
    std::string text;
    for (const int units : layers) text += (text.empty() ? "" : ",") + std::to_string(units);
    return text;
  };
  const bool alike = std::all_of(layouts.begin(), layouts.end(),
                                 [&](const std::vector<int>& l) { return l == layouts.front(); });
  if (alike && layouts.size() > 1)
    return one(layouts.front()) + ", a committee of " + std::to_string(layouts.size());
  std::string text;
  for (const std::vector<int>& l : layouts) text += (text.empty() ? "" : "/") + one(l);
  return text;
}

int run(const Options& o) {
  std::vector<std::vector<int>> layouts;                   // none given: the library's default
  if (!o.hidden.empty()) parseLayouts(o.hidden, layouts);  // checked by the option's validator
  if (layouts.size() > 1 && o.committee > 1) {
    std::cerr << "somod train: --committee " << o.committee << " with " << layouts.size()
              << " networks in --hidden " << o.hidden << ": give one or the other\n";
    return kUsage;
  }
  std::vector<runtime::ObjectModel> objects;
  runtime::MeshCache meshes;
  bool bad = false;
  for (const std::string& path : o.objects) {
    formats::ObjectRead read = formats::readObjectFile(path);
    printDiagnostics(read.diagnostics);
    if (!read.ok()) {
      bad = true;
      continue;
    }
    formats::Diagnostics d;
    auto compiled = runtime::compileObject(
        std::make_shared<const formats::SmartObject>(std::move(*read.object)), {}, meshes, d);
    printDiagnostics(d);
    if (!compiled) {
      bad = true;
      continue;
    }
    objects.push_back(std::move(*compiled));
  }
  if (bad) {
    std::cerr << "somod train: fix the object files above first\n";
    return kUsage;
  }
  runtime::TrainingOptions t;
  t.classifier = o.classifier;
  t.views = o.views;
  t.noise = o.noise;
  t.seed = o.seed;
  if (layouts.size() == 1) t.classifierOptions.hidden = layouts.front();
  t.classifierOptions.committee = o.committee;
  if (layouts.size() > 1) t.classifierOptions.members = layouts;
  if (o.epochs > 0) t.classifierOptions.iterations = o.epochs;
  t.classifierOptions.rprop = o.rprop;
  t.classifierOptions.seed = o.seed;
  t.pipeline.retina.fieldOfView = o.fov;
  t.pipeline.extractor = o.extractor;
  t.stretch = o.stretch;
  const runtime::ExtractorManifest manifest = runtime::makeExtractor(o.extractor)->manifest();
  if (!o.fovea.empty()) {  // checked by the option's validator
    parseFovea(o.fovea, t.pipeline.fovealColumns, t.pipeline.fovealRows);
  } else if (manifest.fovealColumns > 0 && manifest.fovealRows > 0) {
    t.pipeline.fovealColumns = manifest.fovealColumns;
    t.pipeline.fovealRows = manifest.fovealRows;
  }
  const bool foveal = manifest.foveal;
  if (!foveal && (!o.fovea.empty() || !o.foveaDepth.empty())) {
    std::cerr << "somod train: --fovea and --fovea-depth set the foveal view, and '" << o.extractor
              << "' reads the overview strips without a saccade\n";
    return kUsage;
  }
  t.pipeline.fovealStereo = foveal && o.foveaDepth != "overview";
  if (o.retina == "2d") {
    t.pipeline.retina.width = o.width > 0 ? o.width : 64;
    t.pipeline.retina.height = t.pipeline.retina.width;
  } else {
    t.pipeline.retina.width = o.width > 0 ? o.width : 128;
    t.pipeline.retina.height = 1;
  }
  runtime::TrainingReport report;
  std::string error;
  std::unique_ptr<runtime::PerceptionModel> model;
  {
    Bar bar;
    model = runtime::trainPerception(objects, t, report, error, std::ref(bar));
  }
  if (!model) {
    std::cerr << "somod train: " << error << "\n";
    return kFailed;
  }
  char notes[256];
  std::snprintf(notes, sizeof notes,
                "%d views per class, noise %.3f, seed %llu, held-out accuracy %.4f", o.views,
                o.noise, static_cast<unsigned long long>(o.seed), report.test.accuracy);
  model->notes = notes;
  if (o.classifier == "mlp") {
    model->notes += "; hidden layers " + layoutText(runtime::mlpLayouts(t.classifierOptions));
  }
  if (!foveal)
    model->notes += "; no saccade";
  else if (!t.pipeline.fovealStereo)
    model->notes += "; depth from the overview";
  const formats::Diagnostics saved = model->save(o.out);
  printDiagnostics(saved);
  if (saved.hasErrors()) return kUsage;
  const runtime::Evaluation& e = report.test;
  std::printf(
      "%s classifier, %s; %zu training views, %zu held-out views; rendering %.1f s, training %.1f "
      "s\n",
      o.classifier.c_str(), t.pipeline.describe().c_str(), report.trainViews, report.testViews,
      report.renderSeconds, report.trainSeconds);
  std::printf("\n%-12s %8s\n", "class", "accuracy");
  for (std::size_t c = 0; c < e.classes.size(); ++c)
    std::printf("%-12s %7.2f%%\n", e.classes[c].c_str(), 100 * e.perClass[c]);
  std::printf("%-12s %7.2f%%\n\nconfusion (rows: true class, columns: predicted)\n%-12s", "all",
              100 * e.accuracy, "");
  for (std::size_t c = 0; c < e.classes.size(); ++c) std::printf(" %8.8s", e.classes[c].c_str());
  std::printf(" %8s\n", "unknown");
  for (std::size_t r = 0; r < e.classes.size(); ++r) {
    std::printf("%-12s", e.classes[r].c_str());
    for (int v : e.confusion[r]) std::printf(" %8d", v);
    std::printf("\n");
  }
  std::printf("\nmodel written to %s\n", o.out.c_str());
  if (o.json) {
    nlohmann::ordered_json j;
    j["model"] = o.out;
    j["classifier"] = o.classifier;
    j["retina"] = o.retina;
    j["classes"] = e.classes;
    j["train_views"] = report.trainViews;
    j["test_views"] = report.testViews;
    j["accuracy"] = e.accuracy;
    nlohmann::ordered_json per = nlohmann::ordered_json::object();
    for (std::size_t c = 0; c < e.classes.size(); ++c) per[e.classes[c]] = e.perClass[c];
    j["per_class"] = per;
    j["confusion"] = e.confusion;
    j["render_seconds"] = report.renderSeconds;
    j["train_seconds"] = report.trainSeconds;
    std::printf("%s\n", j.dump().c_str());
  }
  return kOk;
}

}  // namespace

void addTrain(CLI::App& app, int* exitCode) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("train", "Train perception on the perceptible classes of some objects");
  cmd->add_option("objects", o->objects, "Object files (.smobj)")->required();
  cmd->add_option("--out", o->out, "Model file to write (OpenCV FileStorage, .yml)")->required();
  cmd->add_option("--classifier", o->classifier, "mlp (back-propagation), som or knn")
      ->check(CLI::IsMember({"mlp", "som", "knn"}));
  cmd->add_option("--retina", o->retina, "1d strips or 2d images")
      ->check(CLI::IsMember({"1d", "2d"}));
  cmd->add_option("--width", o->width, "Retina width in pixels (128 for 1d, 64 for 2d)")
      ->check(within(8, 1024, "pixels"));
  cmd->add_option("--fov", o->fov, "Horizontal field of view, radians")
      ->check(within(0.1, 3.0, "radians"));
  cmd->add_option("--views", o->views, "Views rendered per class")
      ->check(within(10, 100000, "views"));
  cmd->add_option("--noise", o->noise, "Retina noise standard deviation")
      ->check(within(0.0, 0.5, "a standard deviation (grey levels)"));
  cmd->add_option("--seed", o->seed, "Seed of the views and the training");
  cmd->add_option("--hidden", o->hidden,
                  "Hidden units of the MLP, one layer (40) or several, input side first (60,30); "
                  "a committee of networks of other layers with / between them; 40/60,30 when "
                  "not given (40 with --committee)")
      ->check(CLI::Validator(
          [](const std::string& text) {
            std::vector<std::vector<int>> layouts;
            return parseLayouts(text, layouts);
          },
          "UNITS[,UNITS...][/...]"));
  cmd->add_option("--epochs", o->epochs,
                  "Training epochs of the MLP (at most; it stops earlier once 8 rounds of 10 in a "
                  "row do no better on a tenth of the views set aside) or the SOM (default "
                  "2000)")
      ->check(within(1, 100000, "epochs"));
  cmd->add_flag("--rprop", o->rprop, "Train the MLP with resilient propagation");
  cmd->add_option("--committee", o->committee,
                  "Train this many MLPs, each from its own initial weights, and average their "
                  "scores (1)")
      ->check(within(1, runtime::kMaxCommittee, "networks"));
  std::vector<std::string> extractors;
  for (const runtime::ExtractorManifest& m : runtime::extractorManifests())
    extractors.push_back(m.name);
  cmd->add_option("--extractor", o->extractor, "Feature extractor")
      ->check(CLI::IsMember(extractors));
  cmd->add_option("--stretch", o->stretch,
                  "Primitives are trained stretched by 1/S to S per axis (1: not at all)")
      ->check(within(1.0, 4.0, "a factor"));
  cmd->add_option("--fovea", o->fovea,
                  "Columns x rows of the foveal view (32x48; fewer rays make a faster look)")
      ->check(CLI::Validator(
          [](const std::string& text) {
            int columns = 0, rows = 0;
            return parseFovea(text, columns, rows);
          },
          "COLUMNSxROWS"));
  cmd->add_option("--fovea-depth", o->foveaDepth,
                  "Where sizes in metres get their depth: both eyes' foveal views (stereo) or "
                  "the overview strips only (overview, as models made before 18 December 2026); "
                  "stereo when not given")
      ->check(CLI::IsMember({"stereo", "overview"}));
  cmd->add_flag("--json", o->json, "End with a JSON summary");
  cmd->footer("Exit status: 0 trained, 1 training failed, 2 bad input.");
  cmd->callback([o, exitCode] { *exitCode = run(*o); });
}

}  // namespace somod::cli
