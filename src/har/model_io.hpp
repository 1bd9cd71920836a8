#pragma once
/// Plain-text model records shared by the classifiers' save()/load():
///   <name> <version>
///   <key> <integer>                      (counts)
///   matrix <key> <rows> <cols>  + rows of doubles
///   ints <key> <size>           + integers
///   end <name>
/// Doubles are written in the shortest form std::from_chars reads back to the same bits
/// (exact round trip, locale-independent; inf/nan spelled as std::to_chars does). Every
/// read checks the stream; any failure throws core::InputError("model", 0, <name>,
/// "truncated or corrupt: ...").
#include <Eigen/Core>
#include <iosfwd>
#include <string>
#include <string_view>

namespace isense::har::detail {

class ModelWriter {
 public:
  /// Writes the header line "<name> <version>".
  ModelWriter(std::ostream& out, std::string name, int version);
  void count(std::string_view key, long long value);
  /// One row per line.
  void matrix(std::string_view key, const Eigen::MatrixXd& m);
  void ints(std::string_view key, const Eigen::VectorXi& v);
  /// Writes "end <name>"; throws std::runtime_error if the stream has failed.
  void finish();

 private:
  std::ostream& out_;
  std::string name_;
};

class ModelReader {
 public:
  /// Reads and checks the header; a different name or version is an error.
  ModelReader(std::istream& in, std::string name, int version);
  /// Reads "<key> <integer>" with the integer in [lo, hi].
  long long count(std::string_view key, long long lo, long long hi);
  /// Reads a matrix that must be exactly rows × cols.
  Eigen::MatrixXd matrix(std::string_view key, Eigen::Index rows, Eigen::Index cols);
  /// Reads `size` integers, each in [lo, hi].
  Eigen::VectorXi ints(std::string_view key, Eigen::Index size, int lo, int hi);
  /// Reads the closing "end <name>".
  void finish();
  [[noreturn]] void fail(const std::string& reason) const;

 private:
  std::string token(std::string_view what);
  void expect(std::string_view word, std::string_view what);
  long long integer(std::string_view what, long long lo, long long hi);
  double real(std::string_view what);
  std::istream& in_;
  std::string name_;
};

}  // namespace isense::har::detail
