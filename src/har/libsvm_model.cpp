#include "har/libsvm_model.hpp"

#include <cmath>
#include <string>

#include "har/learn_io.hpp"

namespace isense::har::detail {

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

void LibsvmModel::write(TokenWriter& w) const {
  w.word("libsvm").word("kernel").integer(param_.kernel_type).word("gamma").real(param_.gamma);
  w.word("degree").integer(param_.degree).word("coef0").real(param_.coef0).newline();
  w.word("classes").integer(nr_class_).word("sv").integer(l_).newline();
  w.word("label");
  for (const int v : label_) w.integer(v);
  w.word("nsv");
  for (const int v : nsv_) w.integer(v);
  w.newline().word("rho").reals(rho_.data(), rho_.size()).newline();
  w.word("coef").reals(coef_.data(), coef_.size()).newline();
  for (int i = 0; i < l_; ++i) {
    const svm_node* p = nodes_.data() + start_[static_cast<std::size_t>(i)];
    std::size_t n = 0;
    while (p[n].index != -1) ++n;
    w.word("x").integer(static_cast<long long>(n));
    for (std::size_t j = 0; j < n; ++j) w.integer(p[j].index).real(p[j].value);
    w.newline();
  }
}

void LibsvmModel::read(TokenReader& r, int label_lo, int label_hi, int max_index) {
  LibsvmModel m;
  m.param_.svm_type = C_SVC;
  r.expect("libsvm");
  r.expect("kernel");
  m.param_.kernel_type = static_cast<int>(r.integer("kernel", LINEAR, SIGMOID));
  r.expect("gamma");
  m.param_.gamma = r.real("gamma");
  r.expect("degree");
  m.param_.degree = static_cast<int>(r.integer("degree", 0, 1 << 20));
  r.expect("coef0");
  m.param_.coef0 = r.real("coef0");
  if (!std::isfinite(m.param_.gamma) || !std::isfinite(m.param_.coef0)) r.fail("gamma", "non-finite kernel parameter");
  r.expect("classes");
  m.nr_class_ = static_cast<int>(r.integer("classes", 2, label_hi - label_lo + 1));
  r.expect("sv");
  m.l_ = static_cast<int>(r.integer("sv", 0, 1 << 30));
  r.expect("label");
  for (int k = 0; k < m.nr_class_; ++k) {
    const int v = static_cast<int>(r.integer("label", label_lo, label_hi));
    for (const int u : m.label_)
      if (u == v) r.fail("label", "label " + std::to_string(v) + " repeated");
    m.label_.push_back(v);
  }
  r.expect("nsv");
  long long total = 0;
  for (int k = 0; k < m.nr_class_; ++k) {
    m.nsv_.push_back(static_cast<int>(r.integer("nsv", 0, m.l_)));
    total += m.nsv_.back();
  }
  if (total != m.l_) r.fail("nsv", "support-vector counts do not add up to " + std::to_string(m.l_));
  r.expect("rho");
  m.rho_.resize(static_cast<std::size_t>(m.nr_class_) * (m.nr_class_ - 1) / 2);
  r.reals("rho", m.rho_.data(), m.rho_.size());
  r.expect("coef");
  m.coef_.resize(static_cast<std::size_t>(m.nr_class_ - 1) * static_cast<std::size_t>(m.l_));
  r.reals("coef", m.coef_.data(), m.coef_.size());
  for (const auto* v : {&m.rho_, &m.coef_})
    for (const double x : *v)
      if (!std::isfinite(x)) r.fail("coef", "non-finite value");
  for (int i = 0; i < m.l_; ++i) {
    r.expect("x");
    const auto n = r.integer("sv length", 0, max_index);
    m.start_.push_back(m.nodes_.size());
    int last = 0;
    for (long long j = 0; j < n; ++j) {
      const int index = static_cast<int>(r.integer("sv index", last + 1, max_index));
      const double value = r.real("sv value");
      if (!std::isfinite(value)) r.fail("sv value", "non-finite value");
      m.nodes_.push_back({index, value});
      last = index;
    }
    m.nodes_.push_back({-1, 0.0});
  }
  m.bind();
  *this = std::move(m);
}

}  // namespace isense::har::detail
