#pragma once
/// A deep copy of a LIBSVM classification model that owns all its memory, so it is
/// independent of the training problem (a model from svm_train points into the problem's
/// svm_node arrays) and needs no svm_free_and_destroy_model. LIBSVM reads it through a
/// non-owning svm_model view.
#include <libsvm/svm.h>

#include <cstddef>
#include <iosfwd>
#include <vector>

namespace isense::har::detail {

class LibsvmModel {
 public:
  LibsvmModel() = default;
  /// Copies everything svm_predict_values needs from `m` (C-SVC with any kernel).
  explicit LibsvmModel(const svm_model& m);
  LibsvmModel(const LibsvmModel&) = delete;
  LibsvmModel& operator=(const LibsvmModel&) = delete;
  // Moving std::vectors keeps their buffers, so the view's pointers stay valid.
  LibsvmModel(LibsvmModel&&) noexcept = default;
  LibsvmModel& operator=(LibsvmModel&&) noexcept = default;

  /// The view LIBSVM's prediction functions read; valid while *this lives.
  const svm_model* view() const { return &view_; }
  int nr_class() const { return nr_class_; }
  int num_sv() const { return l_; }
  const std::vector<int>& labels() const { return label_; }

  /// Writes/reads all fields exactly as a "libsvm" record of model_io.hpp, support vectors
  /// as a dense l × dimension matrix (our SVs always hold every index 1..dimension).
  /// read() throws core::InputError unless labels are distinct and in [label_lo, label_hi],
  /// the counts agree and every value is finite.
  void write(std::ostream& out, int dimension) const;
  void read(std::istream& in, int label_lo, int label_hi, int dimension);

 private:
  void bind();

  svm_parameter param_{};
  int nr_class_ = 0, l_ = 0;
  std::vector<svm_node> nodes_;      ///< all SVs, each terminated by index −1
  std::vector<std::size_t> start_;   ///< offset of SV i in nodes_
  std::vector<double> coef_;         ///< (nr_class−1) × l, row-major
  std::vector<double> rho_;          ///< nr_class(nr_class−1)/2
  std::vector<int> label_, nsv_;     ///< nr_class each
  std::vector<svm_node*> sv_ptr_;
  std::vector<double*> coef_ptr_;
  svm_model view_{};
};

/// The svm_node sequence of a dense row: indices 1..n, then the −1 terminator.
template <class Row>
void to_nodes(const Row& row, std::vector<svm_node>& out) {
  out.resize(static_cast<std::size_t>(row.size()) + 1);
  for (int j = 0; j < static_cast<int>(row.size()); ++j) out[static_cast<std::size_t>(j)] = {j + 1, row[j]};
  out.back() = {-1, 0.0};
}

}  // namespace isense::har::detail
