// Trained perception: a small model trained here tells sample primitives apart, survives
// saving and loading, is deterministic for a seed, is safe to share between threads, and
// damaged or mismatched model files are refused with a reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <tuple>
#include <utility>

#include "somod/formats/io.h"
#include "somod/runtime/classifier.h"
#include "somod/runtime/compile.h"
#include "somod/runtime/training.h"

namespace somod::runtime {
namespace {

namespace fs = std::filesystem;

std::vector<ObjectModel> objects(const std::vector<std::string>& names) {
  std::vector<ObjectModel> out;
  MeshCache meshes;
  for (const std::string& n : names) {
    formats::ObjectRead read =
        formats::readObjectFile(std::string(SOMOD_SAMPLES_DIR) + "/objects/" + n + ".smobj");
    EXPECT_TRUE(read.ok()) << n;
    formats::Diagnostics d;
    auto compiled = compileObject(
        std::make_shared<const formats::SmartObject>(std::move(*read.object)), {}, meshes, d);
    EXPECT_TRUE(compiled.has_value()) << n;
    out.push_back(std::move(*compiled));
  }
  return out;
}

// Three primitives of clearly different outline: a cone, a sphere, a box.
struct Trained {
  std::vector<ObjectModel> objects = runtime::objects({"cone", "sphere", "box"});
  TrainingOptions options;
  TrainingReport report;
  std::unique_ptr<PerceptionModel> model;
  // The classifier is seeded with `seed` too unless `classifierSeed` is given (the same
  // views, other initial weights).
  explicit Trained(const std::string& kind, std::uint64_t seed = 5, std::vector<int> hidden = {40},
                   int committee = 1, std::uint64_t classifierSeed = 0) {
    options.classifier = kind;
    options.classifierOptions.hidden = std::move(hidden);
    options.classifierOptions.committee = committee;
    options.views = 90;
    options.seed = seed;
    options.classifierOptions.seed = classifierSeed != 0 ? classifierSeed : seed;
    options.classifierOptions.iterations = 600;
    std::string error;
    model = trainPerception(objects, options, report, error);
    EXPECT_TRUE(model != nullptr) << error;
  }
};

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "somod-classifier-test";
  fs::create_directories(dir);
  return dir / name;
}

std::vector<TrainingView> unseen(const Trained& t, int views) {
  return renderViews(t.objects, t.options, views, 991);  // a seed training never used
}

TEST(Classifier, MlpTellsThreePrimitivesApartFromUnseenViews) {
  const Trained t("mlp");
  ASSERT_TRUE(t.model);
  EXPECT_EQ(t.model->classes(), (std::vector<std::string>{"box", "cone", "sphere"}));
  const Evaluation e = evaluate(*t.model, t.model->classes(), unseen(t, 40));
  EXPECT_GE(e.samples, 100u) << "nearly every view shows its object";
  EXPECT_GE(e.accuracy, 0.9);
  for (double perClass : e.perClass) EXPECT_GE(perClass, 0.8);
}

// With enough views the MLP sets a tenth of its training views aside, trains in rounds of
// 10 epochs, tells after each how many of them it gets wrong, keeps the best network and
// stops once 8 rounds in a row do no better, long before the 2,000 epochs it may take.
TEST(Classifier, MlpTrainingStopsOnceRoundsDoNoBetterOnViewsSetAside) {
  TrainingOptions options;
  options.classifier = "mlp";
  options.views = 150;
  options.seed = 5;
  options.classifierOptions.seed = 5;
  options.classifierOptions.hidden = {40};  // one network's rounds
  std::vector<std::string> rounds;
  options.classifierOptions.progress = [&](const std::string& how) { rounds.push_back(how); };
  TrainingReport report;
  std::string error;
  const std::vector<ObjectModel> three = objects({"cone", "sphere", "box"});
  const auto model = trainPerception(three, options, report, error);
  ASSERT_TRUE(model) << error;
  ASSERT_FALSE(rounds.empty());
  int epochs = 0, wrong = 0, aside = 0, best = 0;
  ASSERT_EQ(std::sscanf(rounds.back().c_str(), "epoch %d: %d of %d set-aside views wrong (best %d)",
                        &epochs, &wrong, &aside, &best),
            4)
      << rounds.back();
  EXPECT_EQ(epochs, 10 * static_cast<int>(rounds.size()));
  EXPECT_LT(epochs, 2000) << "it stopped by itself";
  EXPECT_GE(rounds.size(), 9u) << "at least the 8 rounds that did no better after the first";
  EXPECT_NEAR(aside, 0.1 * static_cast<double>(report.trainViews),
              0.05 * static_cast<double>(report.trainViews));
  EXPECT_LE(best, wrong);
  TrainingOptions same = options;
  const Evaluation e = evaluate(*model, model->classes(), renderViews(three, same, 40, 991));
  EXPECT_GE(e.accuracy, 0.9);
}

TEST(Classifier, SomAndKnnLearnTheSameSetWellAboveChance) {
  for (const std::string kind : {"som", "knn"}) {
    const Trained t(kind);
    ASSERT_TRUE(t.model) << kind;
    EXPECT_EQ(t.model->kind(), kind);
    EXPECT_GE(evaluate(*t.model, t.model->classes(), unseen(t, 40)).accuracy, 0.75) << kind;
  }
}

// Every kind, and an MLP of two hidden layers (--hidden 16,8).
TEST(Classifier, SavedAndLoadedModelsPredictTheSame) {
  for (const auto& [kind, hidden] : std::vector<std::pair<std::string, std::vector<int>>>{
           {"mlp", {40}}, {"som", {40}}, {"knn", {40}}, {"mlp", {16, 8}}}) {
    const Trained t(kind, 5, hidden);
    ASSERT_TRUE(t.model);
    const fs::path file = scratch(kind + std::to_string(hidden.size()) + ".yml");
    ASSERT_FALSE(t.model->save(file.string()).hasErrors());
    formats::Diagnostics d;
    const auto loaded = PerceptionModel::load(file.string(), d);
    ASSERT_TRUE(loaded) << (d.empty() ? "" : formats::formatDiagnostic(d.items()[0]));
    EXPECT_EQ(loaded->classes(), t.model->classes());
    EXPECT_EQ(loaded->kind(), kind);
    EXPECT_TRUE(loaded->pipeline() == t.model->pipeline());
    EXPECT_TRUE(loaded->pipeline().fovealStereo);
    EXPECT_TRUE(loaded->pipeline().widenFovea);
    std::ifstream in(file);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    if (kind == "mlp") {
      EXPECT_NE(text.find(hidden.size() == 1 ? "[ 260, 40, 3 ]" : "[ 260, 16, 8, 3 ]"),
                std::string::npos)
          << "the layer sizes in the file";
    }
    // A model made before foveal stereo has no such key: it loads with the overview's depth.
    const std::size_t key = text.find("   foveal_stereo: 1\n");
    ASSERT_NE(key, std::string::npos);
    text.erase(key, std::string("   foveal_stereo: 1\n").size());
    std::ofstream(file) << text;
    // Nor, before 22 December 2026, a widen_fovea key: its fine views did not widen.
    const std::size_t widen = text.find("   widen_fovea: 1\n");
    ASSERT_NE(widen, std::string::npos);
    text.erase(widen, std::string("   widen_fovea: 1\n").size());
    std::ofstream(file) << text;
    const auto old = PerceptionModel::load(file.string(), d);
    ASSERT_TRUE(old);
    EXPECT_FALSE(old->pipeline().fovealStereo);
    EXPECT_FALSE(old->pipeline().widenFovea);
    EXPECT_FALSE(old->pipeline() == t.model->pipeline());
    for (const TrainingView& v : unseen(t, 10)) {
      const Prediction a = t.model->predict(v.features), b = loaded->predict(v.features);
      EXPECT_EQ(a.label, b.label) << kind;
      EXPECT_NEAR(a.confidence, b.confidence, 1e-5) << kind;
    }
  }
}

TEST(Classifier, ABatchPredictsAsOneAtATime) {
  for (const std::string kind : {"mlp", "som", "knn"}) {
    const Trained t(kind);
    ASSERT_TRUE(t.model);
    const std::vector<TrainingView> views = unseen(t, 6);
    std::vector<float> rows;
    for (const TrainingView& v : views)
      rows.insert(rows.end(), v.features.begin(), v.features.end());
    const std::vector<Prediction> batch =
        t.model->predictBatch(rows, static_cast<int>(views.size()));
    ASSERT_EQ(batch.size(), views.size()) << kind;
    for (std::size_t i = 0; i < views.size(); ++i) {
      const Prediction one = t.model->predict(views[i].features);
      EXPECT_EQ(batch[i].label, one.label) << kind;
      EXPECT_NEAR(batch[i].confidence, one.confidence, 1e-5) << kind;
    }
  }
}

TEST(Classifier, TheSameSeedTrainsTheSameModel) {
  const Trained a("mlp", 11), b("mlp", 11);
  ASSERT_TRUE(a.model && b.model);
  EXPECT_EQ(a.report.test.accuracy, b.report.test.accuracy);
  for (const TrainingView& v : unseen(a, 8)) {
    const Prediction pa = a.model->predict(v.features), pb = b.model->predict(v.features);
    EXPECT_EQ(pa.label, pb.label);
    EXPECT_EQ(pa.confidence, pb.confidence);
  }
}

TEST(Classifier, BelowTheConfidenceThresholdTheAnswerIsUnknown) {
  const Trained t("mlp");
  ASSERT_TRUE(t.model);
  const std::vector<TrainingView> views = unseen(t, 5);
  const Prediction sure = t.model->predict(views[0].features);
  ASSERT_GE(sure.label, 0);
  EXPECT_EQ(t.model->predict(views[0].features, sure.confidence + 1e-3).label, -1);
  EXPECT_EQ(t.model->predict(views[0].features, sure.confidence - 1e-3).label, sure.label);
}

TEST(Classifier, OneModelPredictsFromManyThreadsAsFromOne) {
  const Trained t("mlp");
  ASSERT_TRUE(t.model);
  const std::vector<TrainingView> views = unseen(t, 20);
  std::vector<Prediction> expected;
  for (const TrainingView& v : views) expected.push_back(t.model->predict(v.features));
  std::vector<int> mismatches(4, 0);
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k)
    threads.emplace_back([&, k] {
      for (int round = 0; round < 25; ++round)
        for (std::size_t i = 0; i < views.size(); ++i) {
          const Prediction p = t.model->predict(views[i].features);
          if (p.label != expected[i].label || p.confidence != expected[i].confidence)
            ++mismatches[static_cast<std::size_t>(k)];
        }
    });
  for (std::thread& th : threads) th.join();
  for (int m : mismatches) EXPECT_EQ(m, 0);
}

// predict() runs its own forward pass over the MLP's weights (OpenCV's predict() on one row
// is slow to set up): its scores must be OpenCV's, for a model trained here and for the
// shipped model read from its file.
void expectOpenCVScores(const PerceptionModel& model, const std::vector<TrainingView>& views) {
  ASSERT_FALSE(views.empty());
  for (const TrainingView& v : views) {
    std::vector<float> ours, library;
    ASSERT_TRUE(model.compareScores(v.features, ours, library));
    ASSERT_EQ(ours.size(), model.classes().size());
    ASSERT_EQ(ours.size(), library.size());
    for (std::size_t c = 0; c < ours.size(); ++c) EXPECT_NEAR(ours[c], library[c], 1e-5);
    EXPECT_EQ(std::max_element(ours.begin(), ours.end()) - ours.begin(),
              std::max_element(library.begin(), library.end()) - library.begin());
  }
}

TEST(Classifier, TheMlpForwardPassGivesOpenCVsScores) {
  const Trained t("mlp");
  ASSERT_TRUE(t.model);
  expectOpenCVScores(*t.model, unseen(t, 20));
  formats::Diagnostics d;
  const auto shipped =
      PerceptionModel::load(std::string(SOMOD_RESOURCE_DIR) + "/models/default-1d.yml", d);
  ASSERT_TRUE(shipped);
  TrainingOptions options;
  options.pipeline = shipped->pipeline();
  expectOpenCVScores(*shipped, renderViews(t.objects, options, 10, 992));
  // Kinds without scores of their own say so.
  const Trained knn("knn");
  std::vector<float> ours, library;
  EXPECT_FALSE(knn.model->compareScores(unseen(knn, 1).front().features, ours, library));
}

std::string loadError(const fs::path& file) {
  formats::Diagnostics d;
  const auto m = PerceptionModel::load(file.string(), d);
  EXPECT_FALSE(m) << file;
  EXPECT_TRUE(d.hasErrors()) << file;
  return d.empty() ? "" : formats::formatDiagnostic(d.items()[0]);
}

void write(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

// The text of a model saved to a scratch file.
std::string savedText(const PerceptionModel& model, const std::string& name) {
  const fs::path file = scratch(name);
  EXPECT_FALSE(model.save(file.string()).hasErrors()) << name;
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The first number in `text` after each of `marks` in turn replaced by `by`.
std::string replaceNumber(std::string text, const std::vector<std::string>& marks,
                          const std::string& by) {
  std::size_t at = 0;
  for (const std::string& mark : marks) {
    at = text.find(mark, at);
    EXPECT_NE(at, std::string::npos) << mark;
    if (at == std::string::npos) return text;
    at += mark.size();
  }
  at = text.find_first_of("0123456789", at);
  while (at > 0 && (text[at - 1] == '-' || text[at - 1] == '.')) --at;
  return text.replace(at, text.find_first_of(", ]\n", at) - at, by);
}

// A number that is not finite in a model file (".Nan", ".Inf", or one out of range, 1e999)
// makes every prediction noise: the model_loader fuzzer found a file whose MLP, with an
// infinite weight, predicted class 0 with confidence NaN, then another class once saved and
// loaded again. Refused wherever it is, for every classifier.
TEST(Classifier, ModelsWithNumbersThatAreNotFiniteAreRefused) {
  const std::tuple<const char*, std::vector<std::string>, const char*> places[] = {
      {"mlp", {"classifier_data:", "weights:"}, "the network's weights hold"},
      {"som", {"classifier_data:", "weights:", "data:"}, "the map holds"},
      {"knn", {"classifier_data:", "samples:", "data:"}, "the neighbours hold"},
  };
  for (const auto& [kind, marks, why] : places) {
    const Trained t(kind);
    ASSERT_TRUE(t.model) << kind;
    const std::string text = savedText(*t.model, std::string("finite-") + kind + ".yml");
    const fs::path file = scratch(std::string("not-finite-") + kind + ".yml");
    for (const char* bad : {".Inf", "-.Inf", ".Nan", "1e999"}) {
      write(file, replaceNumber(text, marks, bad));
      EXPECT_NE(loadError(file).find(std::string(why) + " a number that is not finite"),
                std::string::npos)
          << kind << " with " << bad << " gave " << loadError(file);
    }
    write(file, replaceNumber(text, {"feature_scale:"}, ".Nan"));
    EXPECT_NE(loadError(file).find("the feature normalisation holds a number that is not finite"),
              std::string::npos)
        << loadError(file);
  }
  // The fuzzer's file: an infinite feature scale (and a weight of 9.5e503).
  EXPECT_NE(loadError(std::string(SOMOD_TESTS_DIR) + "/fuzz/seeds/models/regression-non-finite.yml")
                .find("the feature normalisation holds a number that is not finite"),
            std::string::npos);
}

// OpenCV replaces an activation parameter of 0 by its default as it reads a network, while
// the file says 0: the model_loader fuzzer found such a file predicting class 0 with
// confidence 0.5 (every score alike), then class 1 at 0.98 once saved and loaded again. A
// network whose scores by somod's forward pass are not OpenCV's is refused.
TEST(Classifier, AnMlpWhoseActivationOpenCVReadsOtherwiseIsRefused) {
  const Trained t("mlp");
  ASSERT_TRUE(t.model);
  std::string text = savedText(*t.model, "activation.yml");
  const fs::path good = scratch("activation.yml");
  const std::size_t at = text.find("f_param1: 1.");
  ASSERT_NE(at, std::string::npos);
  write(good, text.replace(at, 12, "f_param1: 0."));
  EXPECT_NE(loadError(good).find("the network's activation parameters (f_param1 0.000000, "
                                 "f_param2 1.000000) are not the ones OpenCV uses"),
            std::string::npos)
      << loadError(good);
  EXPECT_NE(
      loadError(std::string(SOMOD_TESTS_DIR) + "/fuzz/seeds/models/regression-activation-zero.yml")
          .find("are not the ones OpenCV uses"),
      std::string::npos);
}

TEST(Classifier, DamagedModelFilesAreRefusedWithAReason) {
  const Trained t("mlp");
  ASSERT_TRUE(t.model);
  const std::string text = savedText(*t.model, "good.yml");

  EXPECT_NE(loadError(scratch("missing.yml")).find("does not exist"), std::string::npos);
  write(scratch("empty.yml"), "");
  EXPECT_NE(loadError(scratch("empty.yml")).find("empty.yml"), std::string::npos);
  write(scratch("garbage.yml"), "this is not a model \x01\x02\x03");
  EXPECT_NE(loadError(scratch("garbage.yml")).find("garbage.yml"), std::string::npos);
  // Cut in half: OpenCV may still parse a prefix; the model must not load.
  write(scratch("half.yml"), text.substr(0, text.size() / 2));
  EXPECT_NE(loadError(scratch("half.yml")).find("half.yml"), std::string::npos);
  // A foveal_stereo or a widen_fovea that is neither 0 nor 1.
  for (const std::string name : {"foveal_stereo", "widen_fovea"})
    for (const std::string bad : {"2", "abc", "[ 1, 2 ]", "0.5"}) {
      std::string damaged = text;
      const std::string key = "   " + name + ": 1\n";
      ASSERT_NE(damaged.find(key), std::string::npos) << name;
      damaged.replace(damaged.find(key), key.size(), "   " + name + ": " + bad + "\n");
      write(scratch("flag.yml"), damaged);
      EXPECT_NE(loadError(scratch("flag.yml")).find(name + " is neither 0 nor 1"),
                std::string::npos)
          << name << ": " << bad;
    }
  // A YAML file that is not a somod model.
  write(scratch("other.yml"), "%YAML:1.0\n---\nanswer: 42\n");
  EXPECT_NE(loadError(scratch("other.yml")).find("not a somod perception model"),
            std::string::npos);
  // Found by the model_loader fuzzer: OpenCV throws std::length_error, not cv::Exception,
  // on this file; it used to end the program.
  const std::string fuzzed =
      std::string(SOMOD_TESTS_DIR) + "/fuzz/seeds/models/regression-length-error.yml";
  // (Now refused before OpenCV sees it: its line 789 is of no shape OpenCV writes.)
  EXPECT_NE(loadError(fuzzed).find("line 789: expected 'key: value', '- value' or '-'"),
            std::string::npos);
  // Also found by it: kNN samples without their responses crashed OpenCV's findNearest().
  // The fuzzed file has a damaged key (refused by its shape); the same fault in a file of
  // good shape is caught by the model data check.
  const std::string knn =
      std::string(SOMOD_TESTS_DIR) + "/fuzz/seeds/models/regression-knn-without-responses.yml";
  EXPECT_NE(loadError(knn).find("line 96: expected ':' after the key"), std::string::npos);
  std::ifstream knnGood(std::string(SOMOD_TESTS_DIR) + "/fuzz/seeds/models/knn-patch-2d.yml",
                        std::ios::binary);
  std::string unanswered((std::istreambuf_iterator<char>(knnGood)),
                         std::istreambuf_iterator<char>());
  const std::size_t responses = unanswered.find("responses:");
  ASSERT_NE(responses, std::string::npos);
  unanswered.replace(responses, 10, "responsez:");
  write(scratch("unanswered.yml"), unanswered);
  EXPECT_NE(loadError(scratch("unanswered.yml")).find("samples but 0 responses"), std::string::npos)
      << loadError(scratch("unanswered.yml"));
  // Files on which OpenCV's YAML reader never returns, found by the model_loader fuzzer:
  // refused before it parses them, each with the reason for its first bad line.
  const std::pair<const char*, const char*> hangs[] = {
      {"regression-yaml-hang.yml", "line 2: expected '---'"},
      {"regression-yaml-hang-2.yml", "line 2: expected '---'"},
      // A second document after a tag OpenCV does not write.
      {"regression-yaml-hang-3.yml", "line 3: the YAML tag '!1;'"},
      // "-M--" after a mapping at another indentation; its line 3, a key indented by 5
      // spaces, is refused first.
      {"regression-yaml-hang-4.yml", "line 3: an indentation of 5 spaces"},
      // Keys and items at indentations the writer never uses (1, 0, then 4, 1, 6 and 5).
      {"regression-yaml-hang-5.yml", "line 3: an indentation of 1 space ("},
      // "-   - ", then a bracket opened inside a value ("0eh\x91l[") with keys inside the
      // list it seemed to open; its line 4, an item under the document's start, goes first.
      {"regression-yaml-hang-6.yml", "line 4: indented past a line that opens nothing"},
      // Top-level items indented in turn by 3 and 0 spaces under items that open nothing.
      {"regression-yaml-hang-7.yml", "line 3: indented past a line that opens nothing"},
  };
  for (const auto& [seed, why] : hangs) {
    const std::string file = std::string(SOMOD_TESTS_DIR) + "/fuzz/seeds/models/" + seed;
    EXPECT_NE(loadError(file).find(why), std::string::npos) << seed << " gave " << loadError(file);
  }
  // Made-up files, one for each line rule: the reason and the line it names.
  const std::pair<const char*, const char*> shapes[] = {
      {"classes:\n   -   - box\n", "line 4: a sequence item must be '- value' (one space) or '-'"},
      {"- 0\n", "line 3: an item at the top level"},
      {"classes:\n   - box\n      - cone\n", "line 5: indented past a line that opens nothing"},
      {"classes:\n   - 0eh[ 0\n cols: 1\n", "line 4: a bracket inside a value"},
      {"feature_mean: [ 1., -2.5e-01,\n oc: 5 ]\n", "line 4: ':' inside a list of numbers"},
      {"classes:\n      - box\n", "line 4: indented more than one step"},
      {"somod_model:1\n", "line 3: expected one space after 'key:'"},
      {"classes: [ a ] ]\n", "line 3: a closing bracket that closes nothing"},
  };
  for (const auto& [lines, why] : shapes) {
    write(scratch("shape.yml"), std::string("%YAML:1.0\n---\n") + lines);
    EXPECT_NE(loadError(scratch("shape.yml")).find(why), std::string::npos)
        << lines << " gave " << loadError(scratch("shape.yml"));
  }
  // A matrix claiming more numbers than the file has bytes is refused before OpenCV
  // allocates it.
  std::ifstream knnIn(std::string(SOMOD_TESTS_DIR) + "/fuzz/seeds/models/knn-patch-2d.yml",
                      std::ios::binary);
  std::string huge((std::istreambuf_iterator<char>(knnIn)), std::istreambuf_iterator<char>());
  const std::size_t cols = huge.find("cols: ");
  ASSERT_NE(cols, std::string::npos);
  huge.replace(cols, huge.find('\n', cols) - cols, "cols: 900000000");
  write(scratch("huge.yml"), huge);
  EXPECT_NE(loadError(scratch("huge.yml")).find("numbers cannot be in a file of"),
            std::string::npos)
      << loadError(scratch("huge.yml"));
  // And a matrix size that is not a number, on which OpenCV allocated 8 GiB for a 5 kB file.
  EXPECT_NE(
      loadError(std::string(SOMOD_TESTS_DIR) + "/fuzz/seeds/models/regression-matrix-size.yml")
          .find("line 62: a matrix size must be a whole number, not '$98'"),
      std::string::npos);
}

// A committee of two networks gives the mean of the scores of the two networks trained
// alone from its seeds (seed and seed + 1), survives saving and loading, and a damaged
// member is named.
TEST(Classifier, AnMlpCommitteeAveragesItsNetworksScores) {
  const Trained both("mlp", 5, {40}, 2, 11), first("mlp", 5, {40}, 1, 11),
      second("mlp", 5, {40}, 1, 12);
  ASSERT_TRUE(both.model && first.model && second.model);
  const std::vector<TrainingView> views = unseen(both, 12);
  for (const TrainingView& v : views) {
    std::vector<float> mean, a, b, library;
    ASSERT_TRUE(both.model->compareScores(v.features, mean, library));
    ASSERT_TRUE(first.model->compareScores(v.features, a, library));
    ASSERT_TRUE(second.model->compareScores(v.features, b, library));
    ASSERT_EQ(mean.size(), a.size());
    for (std::size_t k = 0; k < mean.size(); ++k) EXPECT_NEAR(mean[k], 0.5f * (a[k] + b[k]), 1e-5);
  }
  EXPECT_GE(both.report.test.accuracy, 0.9);

  const fs::path file = scratch("committee.yml");
  ASSERT_FALSE(both.model->save(file.string()).hasErrors());
  formats::Diagnostics d;
  const auto loaded = PerceptionModel::load(file.string(), d);
  ASSERT_TRUE(loaded) << (d.empty() ? "" : formats::formatDiagnostic(d.items()[0]));
  for (const TrainingView& v : views) {
    const Prediction x = both.model->predict(v.features), y = loaded->predict(v.features);
    EXPECT_EQ(x.label, y.label);
    EXPECT_NEAR(x.confidence, y.confidence, 1e-5);
  }
  // The second network's first layer cut short.
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::size_t second2 = text.find("layer_sizes", text.find("layer_sizes") + 1);
  ASSERT_NE(second2, std::string::npos);
  text.replace(text.find("[ 260, 40, 3 ]", second2), 14, "[ 260, 41, 3 ]");
  write(scratch("committee-bad.yml"), text);
  EXPECT_NE(loadError(scratch("committee-bad.yml")).find("network 2 of the committee: "),
            std::string::npos)
      << loadError(scratch("committee-bad.yml"));

  ClassifierOptions tooMany;
  tooMany.committee = kMaxCommittee + 1;
  std::string error;
  EXPECT_EQ(PerceptionModel::train("mlp", {"a", "b"}, PipelineSettings(), {0, 1, 1, 0}, 2, {0, 1},
                                   tooMany, error),
            nullptr);
  EXPECT_EQ(error, "a committee of MLPs has 1 to 8 networks, not 9");
}

// With no layers given the MLP is the default committee: a network of 40 hidden units and
// one of 60 and 30 (network 2 from seed + 1), saved as two; with a committee size and no
// layers, networks of 40.
TEST(Classifier, TheDefaultMlpIsANetworkOf40AndOneOf60And30) {
  const Trained mixed("mlp", 5, {}), two("mlp", 5, {}, 2);
  ASSERT_TRUE(mixed.model && two.model);
  EXPECT_GE(mixed.report.test.accuracy, 0.9);
  const auto text = [](const PerceptionModel& m, const std::string& name) {
    const fs::path file = scratch(name);
    EXPECT_FALSE(m.save(file.string()).hasErrors());
    std::ifstream in(file);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  const std::string a = text(*mixed.model, "default-mlp.yml"), b = text(*two.model, "two.yml");
  const std::size_t forty = a.find("[ 260, 40, 3 ]"), sixty = a.find("[ 260, 60, 30, 3 ]");
  EXPECT_NE(forty, std::string::npos);
  EXPECT_NE(sixty, std::string::npos);
  EXPECT_LT(forty, sixty) << "the network of 40 first";
  const std::size_t first = b.find("[ 260, 40, 3 ]");
  ASSERT_NE(first, std::string::npos);
  EXPECT_NE(b.find("[ 260, 40, 3 ]", first + 1), std::string::npos);
  EXPECT_EQ(b.find("[ 260, 60, 30, 3 ]"), std::string::npos);
}

TEST(Classifier, FeaturesOfTheWrongLengthAreUnknown) {
  const Trained t("mlp");
  ASSERT_TRUE(t.model);
  EXPECT_EQ(t.model->predict(std::vector<float>(3, 0.5f)).label, -1);
  EXPECT_EQ(t.model->predict({}).label, -1);
}

}  // namespace
}  // namespace somod::runtime
