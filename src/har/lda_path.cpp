#include "har/lda_path.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>

#include "isense/core/parallel.hpp"

namespace isense::har::detail {

Eigen::MatrixXd LinearScores::scores(const Eigen::MatrixXd& X) const {
  if (X.cols() != shift.size()) throw std::invalid_argument("LinearScores: wrong feature count");
  Eigen::MatrixXd Z(X.rows(), X.cols());
  for (Eigen::Index j = 0; j < X.cols(); ++j) {
    if (scale(j) > 0) Z.col(j) = (X.col(j).array() - shift(j)) / scale(j);
    else Z.col(j).setZero();
  }
  Eigen::MatrixXd s = Z * W;
  s.rowwise() += b;
  return s;
}

LdaShrinkagePath::LdaShrinkagePath(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, const std::vector<int>& group,
                                   int num_classes, int num_groups, unsigned threads)
    : k_(num_classes), d_(static_cast<int>(X.cols())) {
  if (y.size() != X.rows() || static_cast<Eigen::Index>(group.size()) != X.rows())
    throw std::invalid_argument("LdaShrinkagePath: rows, labels and groups differ in length");
  within_.resize(static_cast<std::size_t>(num_groups));
  mean_.assign(static_cast<std::size_t>(num_groups), Eigen::MatrixXd::Zero(k_, d_));
  count_.assign(static_cast<std::size_t>(num_groups), Eigen::VectorXd::Zero(k_));
  core::parallel_for(
      static_cast<std::size_t>(num_groups),
      [&](std::size_t g) {
        std::vector<Eigen::Index> rows;
        for (Eigen::Index i = 0; i < X.rows(); ++i)
          if (group[static_cast<std::size_t>(i)] == static_cast<int>(g)) rows.push_back(i);
        auto& m = mean_[g];
        auto& n = count_[g];
        for (auto i : rows) {
          m.row(y(i)) += X.row(i);
          n(y(i)) += 1;
        }
        for (int c = 0; c < k_; ++c)
          if (n(c) > 0) m.row(c) /= n(c);
        Eigen::MatrixXd centred(static_cast<Eigen::Index>(rows.size()), d_);
        for (std::size_t r = 0; r < rows.size(); ++r)
          centred.row(static_cast<Eigen::Index>(r)) = X.row(rows[r]) - m.row(y(rows[r]));
        within_[g] = Eigen::MatrixXd::Zero(d_, d_);
        within_[g].selfadjointView<Eigen::Lower>().rankUpdate(centred.transpose());
        within_[g].triangularView<Eigen::StrictlyUpper>() = within_[g].transpose();
      },
      threads);
}

std::vector<LinearScores> LdaShrinkagePath::fit(const std::vector<int>& train_groups,
                                                const std::vector<double>& shrinkage) const {
  if (train_groups.empty()) throw std::invalid_argument("LdaShrinkagePath::fit: no training groups");
  Eigen::VectorXd n_c = Eigen::VectorXd::Zero(k_);
  for (int g : train_groups) n_c += count_[static_cast<std::size_t>(g)];
  const double n = n_c.sum();
  Eigen::MatrixXd mu = Eigen::MatrixXd::Zero(k_, d_);  // class means of the training rows
  for (int g : train_groups) mu += count_[static_cast<std::size_t>(g)].asDiagonal() * mean_[static_cast<std::size_t>(g)];
  for (int c = 0; c < k_; ++c)
    if (n_c(c) > 0) mu.row(c) /= n_c(c);
  // Within-class scatter of the union = Σ groups' own + the spread of group means about
  // the union's class means (one low-rank product).
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(d_, d_);
  Eigen::MatrixXd dev(static_cast<Eigen::Index>(train_groups.size()) * k_, d_);
  Eigen::Index r = 0;
  for (int g : train_groups) {
    const auto gi = static_cast<std::size_t>(g);
    S += within_[gi];
    for (int c = 0; c < k_; ++c, ++r)
      dev.row(r) = std::sqrt(count_[gi](c)) * (mean_[gi].row(c) - mu.row(c));
  }
  S.selfadjointView<Eigen::Lower>().rankUpdate(dev.transpose());
  S.triangularView<Eigen::StrictlyUpper>() = S.transpose();
  // Total variance per column = within + between-class spread of the class means.
  const Eigen::RowVectorXd mean = (n_c.transpose() * mu) / n;
  Eigen::RowVectorXd var = S.diagonal().transpose();
  for (int c = 0; c < k_; ++c) var += n_c(c) * (mu.row(c) - mean).array().square().matrix();
  var /= n;
  LinearScores base;
  base.shift = mean;
  base.scale = var.array().sqrt();
  for (Eigen::Index j = 0; j < d_; ++j)
    if (!(base.scale(j) > 1e-12 * std::max(1.0, std::abs(mean(j))))) base.scale(j) = 0.0;
  Eigen::VectorXd inv = Eigen::VectorXd::Zero(d_);
  for (Eigen::Index j = 0; j < d_; ++j)
    if (base.scale(j) > 0) inv(j) = 1.0 / base.scale(j);
  Eigen::MatrixXd cov = inv.asDiagonal() * (S / n) * inv.asDiagonal();
  Eigen::MatrixXd m_std = (mu.rowwise() - mean) * inv.asDiagonal();  // K × D
  int live = 0;
  for (Eigen::Index j = 0; j < d_; ++j) live += base.scale(j) > 0;
  const double target = cov.trace() / std::max(1, live);
  std::vector<LinearScores> out;
  for (double s : shrinkage) {
    Eigen::MatrixXd a = (1.0 - s) * cov;
    for (Eigen::Index j = 0; j < d_; ++j) a(j, j) = base.scale(j) > 0 ? a(j, j) + s * target : 1.0;
    Eigen::LLT<Eigen::MatrixXd> llt(a);
    double ridge = 1e-10 * target;
    while (llt.info() != Eigen::Success) {  // only for s = 0 on a rank-deficient Σ
      a.diagonal().array() += ridge;
      ridge *= 10;
      llt.compute(a);
    }
    LinearScores m = base;
    m.W = llt.solve(m_std.transpose());  // D × K
    m.b.resize(k_);
    for (int c = 0; c < k_; ++c)
      m.b(c) = n_c(c) > 0 ? -0.5 * m_std.row(c).dot(m.W.col(c)) + std::log(n_c(c) / n)
                          : -std::numeric_limits<double>::infinity();
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace isense::har::detail
