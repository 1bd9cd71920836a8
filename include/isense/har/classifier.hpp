#pragma once
/// One interface for the eight classifiers of thesis Sec. 4.4.2 (and later ones).
#include <Eigen/Core>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace isense::har {

/// Options for every classifier; defaults are the thesis's values.
struct ClassifierOptions {
  int knn_k = 7;                    ///< Sec. 4.4.2, k-NN with k = 7
  double svm_gamma = 4.0;           ///< RBF exp(-ζ|x-y|²), ζ = 4 (Sec. 4.4.2)
  double svm_c = 1.0;               ///< LIBSVM default cost
  bool svm_one_vs_one = false;      ///< thesis: one-versus-rest
  int ann_hidden = 12;              ///< 30–12–19 network (Sec. 4.4.2)
  double ann_learning_rate = 0.2;   ///< Sec. 4.4.2
  double ann_init_max = 0.2;        ///< weights U[0, 0.2]
  double ann_target_error = 0.03;   ///< stop at this mean error ...
  int ann_max_epochs = 5000;        ///< ... or this many epochs
  double ann_unclassified = 0.25;   ///< the "unclassified" rule threshold (Sec. 4.4.2)
  double bdm_ridge = 1e-6;          ///< added to a singular covariance's diagonal (relative)
  int dtw_window = -1;              ///< Sakoe–Chiba band; -1 = unconstrained
  unsigned threads = 0;             ///< 0 = default_threads(); used by predict/scores
  unsigned long long seed = 1;      ///< for randomized training (ANN)
  void Validate() const;
};

/// Labels are 0..num_classes-1. predict() may return -1 ("unclassified", ANN only),
/// which counts as an error.
class Classifier {
 public:
  virtual ~Classifier() = default;
  /// Short name: bdm, rba, lsm, knn, dtw1, dtw2, svm, ann.
  virtual std::string name() const = 0;
  virtual void fit(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes) = 0;
  /// N × num_classes; larger = more likely that class (used for ROC, Sec. 4.5.3.1).
  virtual Eigen::MatrixXd scores(const Eigen::MatrixXd& X) const = 0;
  /// Default: arg max of scores().
  virtual Eigen::VectorXi predict(const Eigen::MatrixXd& X) const;
  /// Model parameters only (no options header); load() validates and throws
  /// core::InputError on a truncated or corrupt stream.
  virtual void save(std::ostream& out) const = 0;
  virtual void load(std::istream& in) = 0;
  /// A fresh, unfitted classifier with the same options.
  virtual std::unique_ptr<Classifier> clone_unfitted() const = 0;
  virtual int num_classes() const = 0;
  virtual int num_features() const = 0;
};

/// Names accepted by make_classifier.
std::vector<std::string> classifier_names();
/// Throws std::invalid_argument for an unknown name.
std::unique_ptr<Classifier> make_classifier(const std::string& name,
                                            const ClassifierOptions& options = {});

}  // namespace isense::har
