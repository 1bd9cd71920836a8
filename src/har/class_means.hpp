#pragma once
/// Per-class mean vectors, shared by LSM (Eq. 4.2), DTW₁ and BDM, and the score given to
/// classes that had no training samples.
#include <Eigen/Core>
#include <iosfwd>
#include <limits>
#include <string>

namespace isense::har::detail {

/// Score of a class with no training samples: finite (so sums, softmax and ROC code never
/// meet NaN) and below every score a present class can get (those are floored at
/// kLowestPresentScore), so such a class is never predicted.
inline constexpr double kAbsentClassScore = std::numeric_limits<double>::lowest();
inline constexpr double kLowestPresentScore = std::numeric_limits<double>::lowest() / 2;

struct ClassMeans {
  Eigen::MatrixXd means;   ///< num_classes × D; row of zeros for an absent class
  Eigen::VectorXi counts;  ///< training samples per class
};

/// Means of the rows of X per label (labels already checked to lie in [0, num_classes)).
ClassMeans class_means(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes);

/// The model record of a nearest-mean classifier (LSM, DTW₁): counts and means.
void save_class_means(std::ostream& out, const std::string& name, int version, const ClassMeans& m);
/// Validates what it reads (a class present, finite means); throws core::InputError.
ClassMeans load_class_means(std::istream& in, const std::string& name, int version);

/// The model record of a nearest-neighbour classifier (k-NN, DTW₂): labels and vectors.
struct LabelledVectors {
  int num_classes = 0;
  Eigen::VectorXi labels;
  Eigen::MatrixXd vectors;
};
void save_labelled_vectors(std::ostream& out, const std::string& name, int version, const LabelledVectors& v);
LabelledVectors load_labelled_vectors(std::istream& in, const std::string& name, int version);

}  // namespace isense::har::detail
