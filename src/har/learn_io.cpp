#include "har/learn_io.hpp"

#include <charconv>
#include <cmath>
#include <istream>
#include <ostream>
#include <system_error>

#include "isense/core/error.hpp"

namespace isense::har::detail {

TokenWriter& TokenWriter::word(std::string_view w) {
  out_ << w << ' ';
  return *this;
}

TokenWriter& TokenWriter::integer(long long v) {
  out_ << v << ' ';
  return *this;
}

TokenWriter& TokenWriter::real(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest exact form
  out_.write(buf, r.ptr - buf);
  out_ << ' ';
  return *this;
}

TokenWriter& TokenWriter::reals(const double* v, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) real(v[i]);
  return *this;
}

TokenWriter& TokenWriter::newline() {
  out_ << '\n';
  return *this;
}

void TokenReader::fail(std::string_view field, const std::string& reason) const {
  throw core::InputError(context_, 0, std::string(field), reason);
}

std::string TokenReader::next(std::string_view field) {
  std::string token;
  if (!(in_ >> token)) fail(field, "truncated stream (expected a value)");
  return token;
}

void TokenReader::expect(std::string_view w) {
  const std::string t = next(w);
  if (t != w) fail(w, "expected '" + std::string(w) + "', found '" + t + "'");
}

std::string TokenReader::word(std::string_view field) { return next(field); }

long long TokenReader::integer(std::string_view field, long long lo, long long hi) {
  const std::string t = next(field);
  long long v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (r.ec != std::errc() || r.ptr != t.data() + t.size()) fail(field, "not an integer: '" + t + "'");
  if (v < lo || v > hi)
    fail(field, std::to_string(v) + " outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

double TokenReader::real(std::string_view field) {
  const std::string t = next(field);
  double v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (r.ec != std::errc() || r.ptr != t.data() + t.size()) fail(field, "not a number: '" + t + "'");
  return v;
}

void TokenReader::reals(std::string_view field, double* v, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) v[i] = real(field);
}

}  // namespace isense::har::detail
