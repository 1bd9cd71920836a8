#include "har/model_io.hpp"

#include <algorithm>
#include <charconv>
#include <istream>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "isense/core/error.hpp"

namespace isense::har::detail {
namespace {

constexpr long long kReserveLimit = 1 << 20;

void put_double(std::ostream& out, double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest exact form
  out.write(buf, r.ptr - buf);
}

}  // namespace

ModelWriter::ModelWriter(std::ostream& out, std::string name, int version)
    : out_(out), name_(std::move(name)) {
  out_ << name_ << ' ' << version << '\n';
}

void ModelWriter::count(std::string_view key, long long value) {
  out_ << key << ' ' << value << '\n';
}

void ModelWriter::matrix(std::string_view key, const Eigen::MatrixXd& m) {
  out_ << "matrix " << key << ' ' << m.rows() << ' ' << m.cols() << '\n';
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      if (c) out_ << ' ';
      put_double(out_, m(r, c));
    }
    out_ << '\n';
  }
}

void ModelWriter::ints(std::string_view key, const Eigen::VectorXi& v) {
  out_ << "ints " << key << ' ' << v.size() << '\n';
  for (Eigen::Index i = 0; i < v.size(); ++i) out_ << (i ? " " : "") << v[i];
  out_ << '\n';
}

void ModelWriter::finish() {
  out_ << "end " << name_ << '\n';
  if (!out_) throw std::runtime_error(name_ + ": writing the model failed");
}

ModelReader::ModelReader(std::istream& in, std::string name, int version)
    : in_(in), name_(std::move(name)) {
  const std::string got = token("header");
  if (got != name_) fail("expected a '" + name_ + "' model, got '" + got + "'");
  const long long v = integer("version", std::numeric_limits<long long>::min(),
                              std::numeric_limits<long long>::max());
  if (v != version)
    fail("version " + std::to_string(v) + " not supported (expected " +
         std::to_string(version) + ")");
}

void ModelReader::fail(const std::string& reason) const {
  throw core::InputError("model", 0, name_, "truncated or corrupt: " + reason);
}

std::string ModelReader::token(std::string_view what) {
  std::string t;
  if (!(in_ >> t)) fail("stream ended while reading " + std::string(what));
  return t;
}

void ModelReader::expect(std::string_view word, std::string_view what) {
  const std::string t = token(what);
  if (t != word)
    fail("expected '" + std::string(word) + "' for " + std::string(what) + ", got '" + t + "'");
}

long long ModelReader::integer(std::string_view what, long long lo, long long hi) {
  const std::string t = token(what);
  long long v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (r.ec != std::errc() || r.ptr != t.data() + t.size())
    fail(std::string(what) + ": '" + t + "' is not an integer");
  if (v < lo || v > hi)
    fail(std::string(what) + " = " + t + " outside [" + std::to_string(lo) + ", " +
         std::to_string(hi) + "]");
  return v;
}

double ModelReader::real(std::string_view what) {
  const std::string t = token(what);
  double v = 0.0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (r.ec != std::errc() || r.ptr != t.data() + t.size())
    fail(std::string(what) + ": '" + t + "' is not a number");
  return v;
}

long long ModelReader::count(std::string_view key, long long lo, long long hi) {
  expect(key, key);
  return integer(key, lo, hi);
}

Eigen::MatrixXd ModelReader::matrix(std::string_view key, Eigen::Index rows, Eigen::Index cols) {
  expect("matrix", key);
  expect(key, key);
  const std::string what = "matrix " + std::string(key);
  const long long r = integer(what + " rows", rows, rows);
  const long long c = integer(what + " cols", cols, cols);
  // Grow as values arrive, so a corrupt size cannot demand memory the stream never backs.
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(std::min<long long>(r * c, kReserveLimit)));
  for (long long k = 0; k < r * c; ++k) values.push_back(real(what));
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      values.data(), r, c);
}

Eigen::VectorXi ModelReader::ints(std::string_view key, Eigen::Index size, int lo, int hi) {
  expect("ints", key);
  expect(key, key);
  const std::string what = "ints " + std::string(key);
  const long long n = integer(what + " size", size, size);
  std::vector<int> values;
  values.reserve(static_cast<std::size_t>(std::min<long long>(n, kReserveLimit)));
  for (long long i = 0; i < n; ++i) values.push_back(static_cast<int>(integer(what, lo, hi)));
  return Eigen::Map<const Eigen::VectorXi>(values.data(), static_cast<Eigen::Index>(n));
}

void ModelReader::finish() {
  expect("end", "the closing line");
  expect(name_, "the closing line");
}

}  // namespace isense::har::detail
