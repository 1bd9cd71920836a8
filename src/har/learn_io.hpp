#pragma once
/// Private token stream for saving learned models: whitespace-separated tokens, doubles in
/// the shortest form that std::from_chars reads back to the same bits (exact round trip,
/// locale-independent). Every record ends with "end", so truncation is detected.
#include <cstddef>
#include <iosfwd>
#include <string>
#include <string_view>

namespace isense::har::detail {

class TokenWriter {
 public:
  explicit TokenWriter(std::ostream& out) : out_(out) {}
  TokenWriter& word(std::string_view w);
  TokenWriter& integer(long long v);
  TokenWriter& real(double v);
  TokenWriter& reals(const double* v, std::size_t n);
  TokenWriter& newline();

 private:
  std::ostream& out_;
};

/// Reads what TokenWriter wrote; every failure throws core::InputError naming `context`
/// (e.g. "svm model") as the file and the field being read.
class TokenReader {
 public:
  TokenReader(std::istream& in, std::string context) : in_(in), context_(std::move(context)) {}
  /// Consumes the next token and checks it equals `w`.
  void expect(std::string_view w);
  std::string word(std::string_view field);
  long long integer(std::string_view field, long long lo, long long hi);
  double real(std::string_view field);
  void reals(std::string_view field, double* v, std::size_t n);
  [[noreturn]] void fail(std::string_view field, const std::string& reason) const;

 private:
  std::string next(std::string_view field);
  std::istream& in_;
  std::string context_;
};

}  // namespace isense::har::detail
