#include "har/libsvm_model.hpp"

#include <Eigen/Core>
#include <string>

#include "har/model_io.hpp"

namespace isense::har::detail {
namespace {
constexpr int kFormatVersion = 1;
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
}  // namespace

LibsvmModel::LibsvmModel(const svm_model& m)
    : param_(m.param), nr_class_(m.nr_class), l_(m.l) {
  // Training-only pointers are not needed (and not owned) by the copy.
  param_.nr_weight = 0;
  param_.weight_label = nullptr;
  param_.weight = nullptr;
  for (int i = 0; i < l_; ++i) {
    start_.push_back(nodes_.size());
    const svm_node* p = m.SV[i];
    do nodes_.push_back(*p);
    while ((p++)->index != -1);
  }
  for (int k = 0; k + 1 < nr_class_; ++k) coef_.insert(coef_.end(), m.sv_coef[k], m.sv_coef[k] + l_);
  rho_.assign(m.rho, m.rho + nr_class_ * (nr_class_ - 1) / 2);
  label_.assign(m.label, m.label + nr_class_);
  nsv_.assign(m.nSV, m.nSV + nr_class_);
  bind();
}

void LibsvmModel::bind() {
  sv_ptr_.resize(static_cast<std::size_t>(l_));
  for (int i = 0; i < l_; ++i) sv_ptr_[static_cast<std::size_t>(i)] = nodes_.data() + start_[static_cast<std::size_t>(i)];
  coef_ptr_.resize(static_cast<std::size_t>(nr_class_ > 1 ? nr_class_ - 1 : 0));
  for (std::size_t k = 0; k < coef_ptr_.size(); ++k) coef_ptr_[k] = coef_.data() + k * static_cast<std::size_t>(l_);
  view_ = svm_model{};
  view_.param = param_;
  view_.nr_class = nr_class_;
  view_.l = l_;
  view_.SV = sv_ptr_.data();
  view_.sv_coef = coef_ptr_.data();
  view_.rho = rho_.data();
  view_.label = label_.data();
  view_.nSV = nsv_.data();
  view_.free_sv = 0;
}

void LibsvmModel::write(std::ostream& out, int dimension) const {
  ModelWriter w(out, "libsvm", kFormatVersion);
  w.count("kernel_type", param_.kernel_type);
  w.count("degree", param_.degree);
  w.matrix("kernel", (Eigen::MatrixXd(1, 2) << param_.gamma, param_.coef0).finished());
  w.count("classes", nr_class_);
  w.count("sv", l_);
  w.count("dimension", dimension);
  w.ints("label", Eigen::Map<const Eigen::VectorXi>(label_.data(), nr_class_));
  w.ints("nsv", Eigen::Map<const Eigen::VectorXi>(nsv_.data(), nr_class_));
  w.matrix("rho", Eigen::Map<const Eigen::RowVectorXd>(rho_.data(), static_cast<Eigen::Index>(rho_.size())));
  w.matrix("coef", Eigen::Map<const RowMajor>(coef_.data(), nr_class_ - 1, l_));
  RowMajor sv = RowMajor::Zero(l_, dimension);
  for (int i = 0; i < l_; ++i)
    for (const svm_node* p = sv_ptr_[static_cast<std::size_t>(i)]; p->index != -1; ++p) sv(i, p->index - 1) = p->value;
  w.matrix("sv", sv);
  w.finish();
}

void LibsvmModel::read(std::istream& in, int label_lo, int label_hi, int dimension) {
  ModelReader r(in, "libsvm", kFormatVersion);
  LibsvmModel m;
  m.param_.svm_type = C_SVC;
  m.param_.kernel_type = static_cast<int>(r.count("kernel_type", LINEAR, SIGMOID));
  m.param_.degree = static_cast<int>(r.count("degree", 0, 1 << 20));
  const Eigen::MatrixXd kernel = r.matrix("kernel", 1, 2);
  m.param_.gamma = kernel(0, 0);
  m.param_.coef0 = kernel(0, 1);
  m.nr_class_ = static_cast<int>(r.count("classes", 2, label_hi - label_lo + 1));
  m.l_ = static_cast<int>(r.count("sv", 1, 1 << 30));
  r.count("dimension", dimension, dimension);
  const Eigen::VectorXi label = r.ints("label", m.nr_class_, label_lo, label_hi);
  const Eigen::VectorXi nsv = r.ints("nsv", m.nr_class_, 0, m.l_);
  for (int i = 0; i < m.nr_class_; ++i)
    for (int j = 0; j < i; ++j)
      if (label[i] == label[j]) r.fail("label " + std::to_string(label[i]) + " repeated");
  if (nsv.sum() != m.l_) r.fail("support-vector counts do not add up to " + std::to_string(m.l_));
  const Eigen::MatrixXd rho = r.matrix("rho", 1, m.nr_class_ * (m.nr_class_ - 1) / 2);
  const RowMajor coef = r.matrix("coef", m.nr_class_ - 1, m.l_);
  const RowMajor sv = r.matrix("sv", m.l_, dimension);
  r.finish();
  if (!kernel.allFinite() || !rho.allFinite() || !coef.allFinite() || !sv.allFinite())
    r.fail("non-finite value");
  m.label_.assign(label.data(), label.data() + label.size());
  m.nsv_.assign(nsv.data(), nsv.data() + nsv.size());
  m.rho_.assign(rho.data(), rho.data() + rho.size());
  m.coef_.assign(coef.data(), coef.data() + coef.size());
  for (int i = 0; i < m.l_; ++i) {
    m.start_.push_back(m.nodes_.size());
    for (int j = 0; j < dimension; ++j) m.nodes_.push_back({j + 1, sv(i, j)});
    m.nodes_.push_back({-1, 0.0});
  }
  m.bind();
  *this = std::move(m);
}

}  // namespace isense::har::detail
