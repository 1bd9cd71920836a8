#include "isense/har/classifier.hpp"

#include <cmath>
#include <stdexcept>

#include "isense/core/error.hpp"
#include "isense/har/ann.hpp"
#include "isense/har/bdm.hpp"
#include "isense/har/discriminant.hpp"
#include "isense/har/dtw.hpp"
#include "isense/har/knn.hpp"
#include "isense/har/lsm.hpp"
#include "isense/har/random_forest.hpp"
#include "isense/har/rba.hpp"
#include "isense/har/svm.hpp"
#include "isense/har/xgboost.hpp"

namespace isense::har {
namespace {

void require(bool ok, const char* field, const char* constraint) {
  if (!ok) throw core::OptionError(field, constraint);
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }
bool non_negative(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

void ClassifierOptions::Validate() const {
  require(knn_k >= 1, "knn_k", "must be ≥ 1");
  require(positive(svm_gamma), "svm_gamma", "must be finite and > 0");
  require(positive(svm_c), "svm_c", "must be finite and > 0");
  require(ann_hidden >= 1, "ann_hidden", "must be ≥ 1");
  require(positive(ann_learning_rate), "ann_learning_rate", "must be finite and > 0");
  require(positive(ann_init_max), "ann_init_max", "must be finite and > 0");
  require(non_negative(ann_target_error), "ann_target_error", "must be finite and ≥ 0");
  require(ann_max_epochs >= 1, "ann_max_epochs", "must be ≥ 1");
  require(positive(ann_unclassified), "ann_unclassified", "must be finite and > 0");
  require(non_negative(bdm_ridge), "bdm_ridge", "must be finite and ≥ 0");
  require(dtw_window >= -1, "dtw_window", "must be ≥ 0, or -1 for no band");
  require(xgb_rounds >= 1, "xgb_rounds", "must be ≥ 1");
  require(xgb_max_depth >= 1 && xgb_max_depth <= 32, "xgb_max_depth", "must be in [1, 32]");
  require(positive(xgb_eta) && xgb_eta <= 1.0, "xgb_eta", "must be in (0, 1]");
  require(positive(xgb_subsample) && xgb_subsample <= 1.0, "xgb_subsample", "must be in (0, 1]");
  require(positive(xgb_colsample) && xgb_colsample <= 1.0, "xgb_colsample", "must be in (0, 1]");
  require(non_negative(xgb_min_child_weight), "xgb_min_child_weight", "must be finite and ≥ 0");
  require(non_negative(xgb_lambda), "xgb_lambda", "must be finite and ≥ 0");
  require(rf_trees >= 1, "rf_trees", "must be ≥ 1");
  require(rf_max_features >= 0, "rf_max_features", "must be ≥ 0 (0 = sqrt of the feature count)");
  require(rf_min_samples_leaf >= 1, "rf_min_samples_leaf", "must be ≥ 1");
  require(non_negative(lda_shrinkage) && lda_shrinkage <= 1.0, "lda_shrinkage", "must be in [0, 1]");
  require(non_negative(rqda_lambda) && rqda_lambda <= 1.0, "rqda_lambda", "must be in [0, 1]");
  require(non_negative(rqda_gamma) && rqda_gamma <= 1.0, "rqda_gamma", "must be in [0, 1]");
}

Eigen::VectorXi Classifier::predict(const Eigen::MatrixXd& X) const {
  const Eigen::MatrixXd s = scores(X);
  // First maximum of each row; NaN never wins; a row of NaNs is "unclassified" (-1).
  // Column by column: s is column-major, and feature selection calls this very often.
  Eigen::VectorXi labels = Eigen::VectorXi::Constant(s.rows(), -1);
  Eigen::VectorXd best(s.rows());
  for (Eigen::Index c = 0; c < s.cols(); ++c)
    for (Eigen::Index r = 0; r < s.rows(); ++r) {
      const double v = s(r, c);
      if (labels[r] < 0 ? !std::isnan(v) : v > best[r]) {
        labels[r] = static_cast<int>(c);
        best[r] = v;
      }
    }
  return labels;
}

std::vector<std::string> classifier_names() {
  return {"bdm", "rba", "lsm", "knn", "dtw1", "dtw2", "svm", "ann", "lda", "rqda", "rf", "xgb"};
}

std::unique_ptr<Classifier> make_classifier(const std::string& name,
                                            const ClassifierOptions& options) {
  options.Validate();
  if (name == "bdm") return std::make_unique<Bdm>(options);
  if (name == "rba") return std::make_unique<Rba>(options);
  if (name == "lsm") return std::make_unique<Lsm>(options);
  if (name == "knn") return std::make_unique<Knn>(options);
  if (name == "dtw1") return std::make_unique<Dtw1>(options);
  if (name == "dtw2") return std::make_unique<Dtw2>(options);
  if (name == "svm") return std::make_unique<Svm>(options);
  if (name == "ann") return std::make_unique<Ann>(options);
  if (name == "lda") return std::make_unique<Lda>(options);
  if (name == "rqda") return std::make_unique<Rqda>(options);
  if (name == "rf") return std::make_unique<RandomForest>(options);
  if (name == "xgb") return std::make_unique<Xgb>(options);
  std::string known;
  for (const auto& n : classifier_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown classifier '" + name + "' (known: " + known + ")");
}

}  // namespace isense::har
