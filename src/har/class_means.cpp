#include "har/class_means.hpp"

#include "har/model_io.hpp"

namespace isense::har::detail {

ClassMeans class_means(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes) {
  ClassMeans m;
  m.means = Eigen::MatrixXd::Zero(num_classes, X.cols());
  m.counts = Eigen::VectorXi::Zero(num_classes);
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    m.means.row(y[i]) += X.row(i);
    ++m.counts[y[i]];
  }
  for (int c = 0; c < num_classes; ++c)
    if (m.counts[c] > 0) m.means.row(c) /= static_cast<double>(m.counts[c]);
  return m;
}

void save_class_means(std::ostream& out, const std::string& name, int version, const ClassMeans& m) {
  ModelWriter w(out, name, version);
  w.count("classes", m.means.rows());
  w.count("features", m.means.cols());
  w.ints("counts", m.counts);
  w.matrix("means", m.means);
  w.finish();
}

ClassMeans load_class_means(std::istream& in, const std::string& name, int version) {
  ModelReader r(in, name, version);
  const auto c = r.count("classes", 1, std::numeric_limits<int>::max());
  const auto d = r.count("features", 1, std::numeric_limits<int>::max());
  ClassMeans m;
  m.counts = r.ints("counts", c, 0, std::numeric_limits<int>::max());
  m.means = r.matrix("means", c, d);
  r.finish();
  if ((m.counts.array() == 0).all()) r.fail("no class has training samples");
  if (!m.means.allFinite()) r.fail("non-finite class mean");
  return m;
}

void save_labelled_vectors(std::ostream& out, const std::string& name, int version, const LabelledVectors& v) {
  ModelWriter w(out, name, version);
  w.count("classes", v.num_classes);
  w.count("features", v.vectors.cols());
  w.count("vectors", v.vectors.rows());
  w.ints("labels", v.labels);
  w.matrix("vectors", v.vectors);
  w.finish();
}

LabelledVectors load_labelled_vectors(std::istream& in, const std::string& name, int version) {
  ModelReader r(in, name, version);
  const auto c = r.count("classes", 1, std::numeric_limits<int>::max());
  const auto d = r.count("features", 1, std::numeric_limits<int>::max());
  const auto n = r.count("vectors", 1, std::numeric_limits<int>::max());
  LabelledVectors v;
  v.num_classes = static_cast<int>(c);
  v.labels = r.ints("labels", n, 0, static_cast<int>(c - 1));
  v.vectors = r.matrix("vectors", n, d);
  r.finish();
  if (!v.vectors.allFinite()) r.fail("non-finite training vector");
  return v;
}

}  // namespace isense::har::detail
