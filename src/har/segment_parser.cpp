#include "har/segment_parser.hpp"

#include <charconv>
#include <cstdint>
#include <cmath>
#include <cstring>
#include <vector>

#include "isense/core/error.hpp"

namespace isense::har::detail {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

bool all_blank(std::string_view s) {
  for (char c : s)
    if (!is_blank(c) && c != '\n') return false;
  return true;
}

std::string column_field(int col) { return "column " + std::to_string(col + 1); }

int count_cells(std::string_view line) {
  int n = 1;
  for (char c : line) n += (c == ',');
  return n;
}

/// The text of the cell starting at `p` (up to the next comma), trimmed, for messages.
std::string cell_text(const char* p, const char* end) {
  const char* q = p;
  while (q < end && *q != ',') ++q;
  while (p < q && is_blank(*p)) ++p;
  while (q > p && is_blank(q[-1])) --q;
  return std::string(p, q);
}

/// Clinger's fast path for plain decimals "[-]ddd[.ddd]" with at most 15 significant
/// digits and at most 22 fraction digits (nearly every cell of the data set): the
/// mantissa and 10^k are exact doubles, so one IEEE division rounds correctly, giving
/// the same value as from_chars. Returns nullptr when the text needs the general parser
/// (exponent, more digits, no digits, inf/nan, ...).
const char* parse_plain_decimal(const char* p, const char* end, double* value) {
  static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                      1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                      1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const bool negative = p < end && *p == '-';
  if (negative) ++p;
  std::uint64_t mantissa = 0;
  int digits = 0, fraction = 0;
  for (; p < end && *p >= '0' && *p <= '9'; ++p, ++digits) mantissa = mantissa * 10 + static_cast<unsigned>(*p - '0');
  if (p < end && *p == '.')
    for (++p; p < end && *p >= '0' && *p <= '9'; ++p, ++digits, ++fraction)
      mantissa = mantissa * 10 + static_cast<unsigned>(*p - '0');
  if (digits == 0 || digits > 15 || fraction > 22) return nullptr;
  if (p < end && (*p == 'e' || *p == 'E' || *p == '.')) return nullptr;
  const double v = static_cast<double>(mantissa) / kPow10[fraction];
  *value = negative ? -v : v;
  return p;
}

/// Parses the 45 cells of one line into `out[0], out[stride], ...`.
void parse_line(std::string_view line, double* out, std::size_t stride, const std::string& name,
                std::size_t lineno) {
  const char* p = line.data();
  const char* end = p + line.size();
  for (int col = 0;; ++col) {
    if (col == kNumChannels)
      throw core::InputError(name, lineno, column_field(col), "expected " +
          std::to_string(kNumChannels) + " columns, found " + std::to_string(count_cells(line)));
    const char* cell = p;
    while (p < end && is_blank(*p)) ++p;
    if (p < end && *p == '+') ++p;  // from_chars rejects an explicit plus sign
    double v = 0.0;
    const char* fast = parse_plain_decimal(p, end, &v);
    std::errc ec{};
    const char* after = fast;
    if (!fast) {
      const auto r = std::from_chars(p, end, v, std::chars_format::general);
      ec = r.ec;
      after = r.ptr;
    }
    while (after < end && is_blank(*after)) ++after;
    const bool ends_cell = after == end || *after == ',';
    if (ec == std::errc::result_out_of_range)
      throw core::InputError(name, lineno, column_field(col),
                             "number out of range: '" + cell_text(cell, end) + "'");
    if (ec != std::errc() || !ends_cell) {
      const std::string text = cell_text(cell, end);
      throw core::InputError(name, lineno, column_field(col),
                             text.empty() ? "empty cell" : "not a number: '" + text + "'");
    }
    if (!std::isfinite(v))
      throw core::InputError(name, lineno, column_field(col),
                             "not a finite number: '" + cell_text(cell, end) + "'");
    out[static_cast<std::size_t>(col) * stride] = v;
    if (after == end) {
      if (col + 1 != kNumChannels)
        throw core::InputError(name, lineno, column_field(col + 1), "expected " +
            std::to_string(kNumChannels) + " columns, found " + std::to_string(col + 1));
      return;
    }
    p = after + 1;
  }
}

}  // namespace

Segment parse_segment(std::string_view text, const std::string& name, bool require_125_rows) {
  // With 125 rows required, cells go straight into the column-major segment; otherwise
  // into a growing row-major buffer.
  constexpr auto kRows = static_cast<std::size_t>(kSamplesPerSegment);
  Segment fixed;
  std::vector<double> grown;
  if (require_125_rows) fixed.resize(kSamplesPerSegment, kNumChannels);
  std::size_t rows = 0, lineno = 0, pos = 0;
  while (pos < text.size()) {
    const char* nl = static_cast<const char*>(std::memchr(text.data() + pos, '\n', text.size() - pos));
    const std::size_t stop = nl ? static_cast<std::size_t>(nl - text.data()) : text.size();
    std::string_view line = text.substr(pos, stop - pos);
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (all_blank(line)) {
      if (all_blank(text.substr(stop))) break;  // trailing blank lines end the file
      throw core::InputError(name, lineno, "", "blank line inside the data");
    }
    if (require_125_rows) {
      if (rows == kRows)
        throw core::InputError(name, lineno, "", "expected " + std::to_string(kRows) + " rows, found more");
      parse_line(line, fixed.data() + rows, kRows, name, lineno);
    } else {
      grown.resize(grown.size() + kNumChannels);
      parse_line(line, grown.data() + rows * kNumChannels, 1, name, lineno);
    }
    ++rows;
    pos = stop + 1;
  }
  if (rows == 0)
    throw core::InputError(name, 1, "", "empty file: expected rows of " +
                                            std::to_string(kNumChannels) + " numbers");
  if (require_125_rows) {
    if (rows != kRows)
      throw core::InputError(name, rows + 1, "", "expected " + std::to_string(kRows) +
                                                     " rows, found " + std::to_string(rows));
    return fixed;
  }
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  return Eigen::Map<const RowMajor>(grown.data(), static_cast<Eigen::Index>(rows), kNumChannels);
}

}  // namespace isense::har::detail
