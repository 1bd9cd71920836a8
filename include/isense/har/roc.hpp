#pragma once
/// One-versus-rest ROC curves from classifier scores (thesis Sec. 4.5.3.1).
#include <Eigen/Core>
#include <vector>

namespace isense::har {

struct RocCurve {
  std::vector<double> fpr, tpr;  ///< from (0,0) to (1,1), thresholds descending
  double auc = 0;                ///< trapezoidal area under the curve
};

/// Class c's instances are positive, all others negative; the score of column c is the
/// decision threshold. Tied scores form one step. Throws when a class has no positive
/// or no negative instance.
RocCurve roc_curve(const Eigen::MatrixXd& scores, const Eigen::VectorXi& labels, int c);

}  // namespace isense::har
