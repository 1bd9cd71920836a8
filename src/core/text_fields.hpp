#pragma once
// Field-level helpers of the line-oriented readers (imu and pdr recordings; private).
#include <algorithm>
#include <cctype>
#include <charconv>
#include <string_view>
#include <system_error>
#include <vector>

namespace isense::core::text {

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

/// Strips one pair of surrounding double quotes.
inline std::string_view unquote(std::string_view s) {
  return s.size() >= 2 && s.front() == '"' && s.back() == '"' ? s.substr(1, s.size() - 2) : s;
}

inline bool equal_nocase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

/// A whole field that parses as a number (sign, digits, exponent, inf/nan spellings).
inline bool is_number(std::string_view s) {
  if (s.starts_with('+') || s.starts_with('-')) s.remove_prefix(1);
  double v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return !s.empty() && ec != std::errc::invalid_argument && ptr == s.data() + s.size();
}

/// The header decides: a tab, else a semicolon, else a comma; `none` if it has none.
inline char detect_delimiter(std::string_view line, char none) {
  for (char d : {'\t', ';', ','})
    if (line.find(d) != std::string_view::npos) return d;
  return none;
}

/// Splits at `delim` into `fields` (cleared first), each passed through `clean`.
template <class Clean>
void split(std::string_view line, char delim, std::vector<std::string_view>& fields, Clean clean) {
  fields.clear();
  for (;;) {
    const std::size_t end = line.find(delim);
    fields.push_back(clean(line.substr(0, end)));
    if (end == std::string_view::npos) return;
    line.remove_prefix(end + 1);
  }
}

}  // namespace isense::core::text
