#pragma once
/// Cross-validated evaluation of a classifier on the feature matrix (Secs. 4.4.3, 4.5).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "isense/har/classifier.hpp"
#include "isense/har/pipeline.hpp"
#include "isense/har/validation.hpp"

namespace isense::har {

/// thesis: normalization and the reduction are fitted once on all data, as the thesis
/// did; strict: they are fitted on each training fold only (no test information leaks).
enum class Mode { Thesis, Strict };
Mode parse_mode(const std::string& name);
std::string mode_name(Mode mode);

/// Strict mode's per-fold classifier inputs (normalization and PCA fitted on each training
/// fold), computed once and shared by every classifier evaluated on the same folds.
struct PreparedFolds {
  CvOptions cv;
  std::string reduce;
  std::vector<Repetition> reps;
  /// [repetition][fold] → (train features, test features)
  std::vector<std::vector<std::pair<Eigen::MatrixXd, Eigen::MatrixXd>>> data;
  double pipeline_seconds_per_fold = 0;
};

struct EvaluationOptions {
  CvOptions cv;
  Mode mode = Mode::Thesis;
  PipelineOptions pipeline;
  ClassifierOptions classifier;
  bool keep_scores = false;  ///< collect test-fold scores of the first repetition (ROC)
  unsigned threads = 0;      ///< folds run in parallel on this many workers
  bool progress = true;
  /// Strict mode only: reuse these per-fold inputs (must match cv and pipeline.reduce).
  const PreparedFolds* prepared = nullptr;
};

struct EvaluationResult {
  std::string classifier, cv, mode, reduce;
  std::vector<double> accuracy_per_repetition;  ///< percent
  double accuracy = 0;  ///< mean over repetitions, percent
  double std = 0;       ///< standard deviation over repetitions (0 for one), percent
  std::vector<double> accuracy_per_fold;  ///< percent, repetition-major
  std::vector<int> fold_subject;          ///< L1O: the held-out subject of each fold
  Eigen::MatrixXi confusion;  ///< [true][predicted], summed over repetitions
  Eigen::MatrixXi confusion_first;  ///< the first repetition's (each vector tested once)
  Eigen::VectorXi unclassified;  ///< per true class, predictions of -1 (ANN), all runs
  Eigen::VectorXi unclassified_first;  ///< the same, first run only
  double train_seconds_per_fold = 0;     ///< mean classifier training time
  double pipeline_seconds_per_fold = 0;  ///< strict mode: normalization + reduction fit
  double predict_ms_per_vector = 0;
  std::size_t model_bytes = 0;  ///< size of the saved classifier of the first fold
  // ROC material (keep_scores): scores and true labels of the first repetition's tests.
  Eigen::MatrixXd scores;
  Eigen::VectorXi score_labels;
  int num_classes = 0;
};

/// Fits the strict-mode pipeline (no label use: PCA or none) on every training fold.
PreparedFolds prepare_strict_folds(const Eigen::MatrixXd& raw, const Eigen::VectorXi& labels,
                                   const std::vector<int>& subjects, const EvaluationOptions& options);

/// raw: N × D raw features (normally 1,170); labels 0..C-1; subjects per row.
EvaluationResult evaluate(const Eigen::MatrixXd& raw, const Eigen::VectorXi& labels,
                          const std::vector<int>& subjects, int num_classes,
                          const std::string& classifier, const EvaluationOptions& options);

}  // namespace isense::har
