#include "har/gaussian_classes_io.hpp"

#include <limits>

#include "har/model_io.hpp"

namespace isense::har::detail {

void save_gaussian_classes(std::ostream& out, const std::string& name, int version, const Eigen::VectorXi& counts,
                           const Eigen::MatrixXd& means, const Eigen::VectorXd& ridges,
                           const std::vector<Eigen::MatrixXd>& chol) {
  const Eigen::Index d = means.cols(), classes = counts.size();
  Eigen::MatrixXd packed = Eigen::MatrixXd::Zero(d * (d + 1) / 2, classes);
  for (Eigen::Index c = 0; c < classes; ++c) {
    if (counts[c] == 0) continue;
    const auto& L = chol[static_cast<std::size_t>(c)];
    Eigen::Index k = 0;
    for (Eigen::Index i = 0; i < d; ++i)
      for (Eigen::Index j = 0; j <= i; ++j) packed(k++, c) = L(i, j);
  }
  ModelWriter w(out, name, version);
  w.count("classes", classes);
  w.count("features", d);
  w.ints("counts", counts);
  w.matrix("means", means);
  w.matrix("ridges", ridges);
  w.matrix("cholesky_lower", packed);
  w.finish();
}

GaussianClasses load_gaussian_classes(std::istream& in, const std::string& name, int version) {
  ModelReader r(in, name, version);
  const auto c = r.count("classes", 1, std::numeric_limits<int>::max());
  const auto d = r.count("features", 1, 1 << 16);  // packed factors are D²/2 per class
  GaussianClasses g;
  g.counts = r.ints("counts", c, 0, std::numeric_limits<int>::max());
  g.means = r.matrix("means", c, d);
  const Eigen::MatrixXd ridges = r.matrix("ridges", c, 1);
  const Eigen::MatrixXd packed = r.matrix("cholesky_lower", d * (d + 1) / 2, c);
  r.finish();
  if ((g.counts.array() == 0).all()) r.fail("no class has training samples");
  if (!g.means.allFinite() || !ridges.allFinite() || !packed.allFinite()) r.fail("non-finite parameter");
  if ((ridges.array() < 0.0).any()) r.fail("negative ridge");
  g.ridges = ridges.col(0);
  g.chol.resize(static_cast<std::size_t>(c));
  for (Eigen::Index k = 0; k < c; ++k) {
    if (g.counts[k] == 0) continue;
    Eigen::MatrixXd L = Eigen::MatrixXd::Zero(d, d);
    Eigen::Index p = 0;
    for (Eigen::Index i = 0; i < d; ++i)
      for (Eigen::Index j = 0; j <= i; ++j) L(i, j) = packed(p++, k);
    if (!(L.diagonal().array() > 0.0).all()) r.fail("Cholesky factor with a pivot ≤ 0");
    g.chol[static_cast<std::size_t>(k)] = std::move(L);
  }
  return g;
}

}  // namespace isense::har::detail
