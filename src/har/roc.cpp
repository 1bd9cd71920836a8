#include "isense/har/roc.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace isense::har {

RocCurve roc_curve(const Eigen::MatrixXd& scores, const Eigen::VectorXi& labels, int c) {
  if (scores.rows() != labels.size() || c < 0 || c >= scores.cols())
    throw std::invalid_argument("roc_curve: scores/labels mismatch or class out of range");
  const Eigen::Index n = labels.size();
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return scores(a, c) > scores(b, c); });
  const double pos = static_cast<double>((labels.array() == c).count());
  const double neg = static_cast<double>(n) - pos;
  if (pos == 0 || neg == 0) throw std::invalid_argument("roc_curve: class needs positive and negative instances");
  RocCurve r;
  r.fpr.push_back(0);
  r.tpr.push_back(0);
  double tp = 0, fp = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    (labels(order[i]) == c ? tp : fp) += 1;
    const bool last_of_tie = i + 1 == order.size() || scores(order[i + 1], c) != scores(order[i], c);
    if (!last_of_tie) continue;
    const double f = fp / neg, t = tp / pos;
    r.auc += 0.5 * (f - r.fpr.back()) * (t + r.tpr.back());
    r.fpr.push_back(f);
    r.tpr.push_back(t);
  }
  return r;
}

}  // namespace isense::har
