#include "har/segment_parser.hpp"

#include <charconv>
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

/// Parses the 45 cells of one line into row `row` of `out` (a row-major buffer).
void parse_line(std::string_view line, double* out, const std::string& name, std::size_t lineno) {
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
    const auto [ptr, ec] = std::from_chars(p, end, v, std::chars_format::general);
    const char* after = ptr;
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
    out[col] = v;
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
  std::vector<double> values;  // row-major
  values.reserve(static_cast<std::size_t>(kSamplesPerSegment) * kNumChannels);
  std::size_t lineno = 0;
  std::size_t pos = 0;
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
    const std::size_t rows = values.size() / kNumChannels;
    if (require_125_rows && rows == static_cast<std::size_t>(kSamplesPerSegment))
      throw core::InputError(name, lineno, "", "expected " + std::to_string(kSamplesPerSegment) +
                                                   " rows, found more");
    values.resize(values.size() + kNumChannels);
    parse_line(line, values.data() + rows * kNumChannels, name, lineno);
    pos = stop + 1;
  }
  const std::size_t rows = values.size() / kNumChannels;
  if (rows == 0)
    throw core::InputError(name, 1, "", "empty file: expected rows of " +
                                            std::to_string(kNumChannels) + " numbers");
  if (require_125_rows && rows != static_cast<std::size_t>(kSamplesPerSegment))
    throw core::InputError(name, rows + 1, "", "expected " + std::to_string(kSamplesPerSegment) +
                                                   " rows, found " + std::to_string(rows));
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  return Eigen::Map<const RowMajor>(values.data(), static_cast<Eigen::Index>(rows), kNumChannels);
}

}  // namespace isense::har::detail
