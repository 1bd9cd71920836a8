// Validation schemes, ROC, the feature pipeline, cross-validated evaluation, model files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "isense/core/error.hpp"
#include "isense/har/evaluation.hpp"
#include "isense/har/model_file.hpp"
#include "isense/har/roc.hpp"
#include "isense/har/validation.hpp"

namespace isense::har {
namespace {

namespace fs = std::filesystem;

/// 19 activities × 8 subjects × n segments of labels.
void grid_labels(int n, std::vector<int>& activity, std::vector<int>& subject) {
  for (int a = 0; a < kNumActivities; ++a)
    for (int s = 0; s < kNumSubjects; ++s)
      for (int k = 0; k < n; ++k) activity.push_back(a), subject.push_back(s);
}

TEST(Validation, RrssTakesFortyOfSixtyPerActivityAndSubject) {
  std::vector<int> act, subj;
  grid_labels(60, act, subj);
  CvOptions o;
  o.scheme = CvScheme::Rrss;
  o.repeats = 3;
  const auto reps = make_folds(act, subj, o);
  ASSERT_EQ(reps.size(), 3u);
  for (const auto& rep : reps) {
    ASSERT_EQ(rep.size(), 1u);
    EXPECT_EQ(rep[0].train.size(), 6080u);  // Sec. 4.5.2
    EXPECT_EQ(rep[0].test.size(), 3040u);
    std::map<std::pair<int, int>, int> train_per_cell;
    for (int i : rep[0].train) ++train_per_cell[{act[static_cast<std::size_t>(i)], subj[static_cast<std::size_t>(i)]}];
    for (const auto& [cell, count] : train_per_cell) EXPECT_EQ(count, 40);
  }
  EXPECT_NE(reps[0][0].test, reps[1][0].test);  // a new random split each run
}

TEST(Validation, PFoldPartitionsEveryRowOnce) {
  std::vector<int> act, subj;
  grid_labels(60, act, subj);
  CvOptions o;
  o.repeats = 2;
  const auto reps = make_folds(act, subj, o);
  for (const auto& rep : reps) {
    ASSERT_EQ(rep.size(), 10u);
    std::vector<int> seen(act.size(), 0);
    for (const auto& f : rep) {
      EXPECT_EQ(f.test.size(), 912u);
      EXPECT_EQ(f.train.size() + f.test.size(), act.size());
      for (int i : f.test) ++seen[static_cast<std::size_t>(i)];
    }
    for (int v : seen) EXPECT_EQ(v, 1);
  }
  EXPECT_EQ(make_folds(act, subj, o)[1][3].test, reps[1][3].test);  // seeded
}

TEST(Validation, L1OHoldsOutOneSubjectPerFold) {
  std::vector<int> act, subj;
  grid_labels(3, act, subj);
  CvOptions o;
  o.scheme = CvScheme::L1O;
  const auto reps = make_folds(act, subj, o);
  ASSERT_EQ(reps.size(), 1u);
  ASSERT_EQ(reps[0].size(), 8u);
  for (std::size_t f = 0; f < 8; ++f) {
    std::set<int> test_subjects, train_subjects;
    for (int i : reps[0][f].test) test_subjects.insert(subj[static_cast<std::size_t>(i)]);
    for (int i : reps[0][f].train) train_subjects.insert(subj[static_cast<std::size_t>(i)]);
    EXPECT_EQ(test_subjects, std::set<int>{static_cast<int>(f)});
    EXPECT_EQ(train_subjects.count(static_cast<int>(f)), 0u);
    EXPECT_EQ(train_subjects.size(), 7u);
  }
  EXPECT_THROW(make_folds({0, 1}, {0, 0}, o), std::invalid_argument);
}

TEST(Roc, HandComputedCurveAndArea) {
  // Class 0 scores: positives 0.9, 0.4; negatives 0.7, 0.1.
  Eigen::MatrixXd s(4, 2);
  s << 0.9, 0, 0.7, 0, 0.4, 0, 0.1, 0;
  Eigen::VectorXi y(4);
  y << 0, 1, 0, 1;
  const RocCurve r = roc_curve(s, y, 0);
  const std::vector<double> fpr = {0, 0, 0.5, 0.5, 1}, tpr = {0, 0.5, 0.5, 1, 1};
  EXPECT_EQ(r.fpr, fpr);
  EXPECT_EQ(r.tpr, tpr);
  EXPECT_DOUBLE_EQ(r.auc, 0.75);
}

TEST(Roc, TiedScoresFormOneStep) {
  Eigen::MatrixXd s = Eigen::MatrixXd::Constant(4, 1, 0.5);
  Eigen::VectorXi y(4);
  y << 0, 1, 0, 1;
  const RocCurve r = roc_curve(s, y, 0);
  ASSERT_EQ(r.fpr.size(), 2u);
  EXPECT_DOUBLE_EQ(r.auc, 0.5);
}

/// Three Gaussian classes in 10 raw dimensions, 8 "subjects" with a subject offset.
struct Synthetic {
  Eigen::MatrixXd raw;
  Eigen::VectorXi y;
  std::vector<int> subjects;
};

Synthetic synthetic(int per_cell, double subject_shift) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0, 1);
  Synthetic s;
  // Few dimensions and a strong class offset so that, after the [0,1] normalization, the
  // class directions keep the largest variance (PCA must find them, not noise).
  const int classes = 3, dims = 10;
  s.raw.resize(classes * 8 * per_cell, dims);
  s.y.resize(s.raw.rows());
  int row = 0;
  for (int c = 0; c < classes; ++c)
    for (int subj = 0; subj < 8; ++subj)
      for (int k = 0; k < per_cell; ++k, ++row) {
        for (int d = 0; d < dims; ++d)
          s.raw(row, d) = (d == c ? 6.0 : 0.0) + subject_shift * (d == 5 ? subj : 0) + n(rng);
        s.y(row) = c;
        s.subjects.push_back(subj);
      }
  return s;
}

TEST(Evaluate, SeparableClassesAndConsistentBookkeeping) {
  const Synthetic s = synthetic(10, 0.0);
  EvaluationOptions o;
  o.cv.repeats = 2;
  o.pipeline.reduce = ReduceSpec::parse("pca:2");  // the plane of the three class means
  o.progress = false;
  for (Mode mode : {Mode::Thesis, Mode::Strict}) {
    o.mode = mode;
    const auto r = evaluate(s.raw, s.y, s.subjects, 3, "bdm", o);
    // Means 6√2σ apart: the Bayes error ≈ 2Φ(−3√2) ≈ 2e-5, so 3 % errors (7 of 240)
    // would mean the pipeline lost the class directions.
    EXPECT_GT(r.accuracy, 97.0);
    EXPECT_EQ(r.accuracy_per_repetition.size(), 2u);
    EXPECT_EQ(r.confusion.sum(), 2 * s.raw.rows());  // every vector tested once per run
    EXPECT_EQ(r.confusion_first.sum(), s.raw.rows());
    double mean = 0;
    for (double a : r.accuracy_per_repetition) mean += a / 2;
    EXPECT_NEAR(r.accuracy, mean, 1e-12);
    EXPECT_NEAR(r.accuracy, 100.0 * r.confusion.trace() / r.confusion.sum(), 1e-9);
  }
}

TEST(Evaluate, PreparedStrictFoldsGiveTheSameResult) {
  const Synthetic s = synthetic(6, 0.5);
  EvaluationOptions o;
  o.mode = Mode::Strict;
  o.cv.repeats = 2;
  o.pipeline.reduce = ReduceSpec::parse("pca:4");
  o.progress = false;
  const auto direct = evaluate(s.raw, s.y, s.subjects, 3, "knn", o);
  const PreparedFolds p = prepare_strict_folds(s.raw, s.y, s.subjects, o);
  o.prepared = &p;
  const auto shared = evaluate(s.raw, s.y, s.subjects, 3, "knn", o);
  EXPECT_EQ(direct.accuracy_per_fold, shared.accuracy_per_fold);
  EXPECT_EQ(direct.confusion, shared.confusion);
  o.cv.seed = 99;  // other folds: must be refused, not silently mixed
  EXPECT_THROW(evaluate(s.raw, s.y, s.subjects, 3, "knn", o), std::invalid_argument);
}

TEST(Evaluate, L1OReportsPerSubjectAndStrictNeverSeesTheTestFold) {
  // Subject-dependent offset along dim 5: the strict pipeline must still classify.
  const Synthetic s = synthetic(5, 0.3);
  EvaluationOptions o;
  o.cv.scheme = CvScheme::L1O;
  o.mode = Mode::Strict;
  o.pipeline.reduce = ReduceSpec::parse("pca:6");
  o.progress = false;
  const auto r = evaluate(s.raw, s.y, s.subjects, 3, "bdm", o);
  ASSERT_EQ(r.fold_subject.size(), 8u);
  for (int f = 0; f < 8; ++f) EXPECT_EQ(r.fold_subject[static_cast<std::size_t>(f)], f);
  EXPECT_GT(r.accuracy, 90.0);
  EXPECT_EQ(r.std, 0.0);  // one run
}

TEST(Evaluate, RejectsInconsistentInput) {
  const Synthetic s = synthetic(2, 0);
  EvaluationOptions o;
  o.progress = false;
  Eigen::VectorXi bad = s.y;
  bad(0) = 7;
  EXPECT_THROW(evaluate(s.raw, bad, s.subjects, 3, "lsm", o), std::invalid_argument);
  EXPECT_THROW(evaluate(s.raw, s.y.head(5), s.subjects, 3, "lsm", o), std::invalid_argument);
  EXPECT_THROW(evaluate(s.raw, s.y, s.subjects, 3, "nosuch", o), std::invalid_argument);
}

TEST(Pipeline, ParsesReductionsAndRejectsBadOnes) {
  EXPECT_EQ(ReduceSpec::parse("pca").dim, 30);
  EXPECT_EQ(ReduceSpec::parse("sffs:7").kind, ReduceSpec::Kind::Sffs);
  EXPECT_EQ(ReduceSpec::parse("none").str(), "none");
  for (const char* bad : {"pca:0", "pca:x", "pca:", "none:3", "lda:3", "pca:3x"})
    EXPECT_THROW(ReduceSpec::parse(bad), std::invalid_argument) << bad;
}

TEST(Pipeline, SaveLoadRoundTripIsExactAndTruncationIsAnError) {
  const Synthetic s = synthetic(4, 0);
  for (const char* spec : {"pca:6", "none"}) {
    PipelineOptions po;
    po.reduce = ReduceSpec::parse(spec);
    FeaturePipeline p(po);
    p.fit(s.raw);
    std::stringstream ss;
    p.save(ss);
    FeaturePipeline q;
    q.load(ss);
    EXPECT_EQ(p.transform(s.raw), q.transform(s.raw)) << spec;
    const std::string text = ss.str();
    std::istringstream cut(text.substr(0, text.size() / 2));
    FeaturePipeline r;
    EXPECT_THROW(r.load(cut), core::InputError) << spec;
  }
}

TEST(Pipeline, RescalesReducedFeaturesToUnitRange) {
  const Synthetic s = synthetic(4, 0);
  PipelineOptions po;
  po.reduce = ReduceSpec::parse("pca:8");
  FeaturePipeline p(po);
  p.fit(s.raw);
  const Eigen::MatrixXd x = p.transform(s.raw);
  EXPECT_EQ(x.cols(), 8);
  EXPECT_NEAR(x.minCoeff(), 0.0, 1e-12);
  EXPECT_NEAR(x.maxCoeff(), 1.0, 1e-12);
}

class ModelFileTest : public ::testing::Test {
 protected:
  static Dataset tiny_dataset() {
    std::mt19937_64 rng(1);
    std::normal_distribution<double> n(0, 1);
    Dataset d;
    for (int a = 0; a < kNumActivities; ++a)
      for (int s = 0; s < 2; ++s)
        for (int k = 0; k < 2; ++k) {
          Segment seg(kSamplesPerSegment, kNumChannels);
          for (Eigen::Index t = 0; t < seg.rows(); ++t)
            for (Eigen::Index c = 0; c < seg.cols(); ++c)
              seg(t, c) = 0.3 * n(rng) + (c == a ? 2.0 * std::sin(0.2 * (a + 1) * static_cast<double>(t)) : 0.0) + a * 0.1;
          d.signals.push_back(seg);
          d.activity.push_back(a);
          d.subject.push_back(s);
          d.segment.push_back(k);
          d.source.push_back("synthetic");
        }
    return d;
  }
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("isense_model_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ModelFileTest, TrainSaveLoadPredictsIdentically) {
  const Dataset d = tiny_dataset();
  PipelineOptions po;
  po.reduce = ReduceSpec::parse("pca:10");
  for (const char* name : {"lsm", "knn", "bdm"}) {
    const TrainedModel m = train_model(d, name, po, {});
    save_model(dir_ / "m.model", m);
    const TrainedModel back = load_model(dir_ / "m.model");
    const auto a = predict_segments(m, d.signals, d.source), b = predict_segments(back, d.signals, d.source);
    int correct = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].label, b[i].label);
      EXPECT_EQ(a[i].score, b[i].score);
      correct += a[i].label == d.activity[i];
    }
    EXPECT_GT(correct, static_cast<int>(a.size()) * 9 / 10) << name;  // training data, separable
    EXPECT_EQ(back.class_names.size(), 19u);
  }
}

TEST_F(ModelFileTest, RejectsOtherVersionsForeignAndTruncatedFiles) {
  const TrainedModel m = train_model(tiny_dataset(), "lsm", {}, {});
  save_model(dir_ / "good.model", m);
  std::ifstream in(dir_ / "good.model");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  auto expect_error = [&](const std::string& content, const std::string& fragment) {
    const fs::path p = dir_ / "bad.model";
    std::ofstream(p) << content;
    try {
      load_model(p);
      FAIL() << fragment;
    } catch (const core::InputError& e) {
      EXPECT_EQ(e.file(), p.string());
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  std::string other = text;
  other.replace(other.find("isense-har-model 2\n"), 19, "isense-har-model 1\n");  // an older format
  expect_error(other, "format version");
  expect_error("hello world\n", "not an isense activity model");
  expect_error(text.substr(0, text.size() / 3), "");
  expect_error(text.substr(0, text.size() - 10), "");
  EXPECT_THROW(load_model(dir_ / "missing.model"), core::InputError);
}

}  // namespace
}  // namespace isense::har
