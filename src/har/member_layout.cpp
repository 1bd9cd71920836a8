#include "har/member_layout.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

#include "isense/core/error.hpp"
#include "isense/har/dataset.hpp"

namespace isense::har::detail {
namespace {

constexpr const char* kExpected =
    "expected aNN/pK/sMM.txt with NN in 01..19, K in 1..8 and MM in 01..60";

std::vector<std::string_view> split_path(std::string_view path) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t slash = std::min(path.find('/', start), path.size());
    if (slash > start) parts.push_back(path.substr(start, slash - start));
    start = slash + 1;
  }
  return parts;
}

/// Parses `text` = prefix + exactly `digits` decimal digits; returns the number or -1.
int prefixed_number(std::string_view text, char prefix, std::size_t digits) {
  if (text.size() != digits + 1 || text[0] != prefix) return -1;
  int v = 0;
  for (std::size_t i = 1; i < text.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(text[i]))) return -1;
    v = v * 10 + (text[i] - '0');
  }
  return v;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

/// A component like "a01", "P3", "s7" or "s07.txt": the vocabulary of the layout.
bool looks_like_layout_part(std::string_view part) {
  std::string p = lower(part);
  if (const auto dot = p.find('.'); dot != std::string::npos) p.resize(dot);
  if (p.size() < 2 || (p[0] != 'a' && p[0] != 'p' && p[0] != 's')) return false;
  return std::all_of(p.begin() + 1, p.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

bool is_documentation(std::string_view file) {
  const std::string f = lower(file);
  for (const char* stem : {"readme", "license", "licence", "citation", "copying", "notice"})
    if (f.rfind(stem, 0) == 0) return true;
  return false;
}

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

}  // namespace

std::string member_name(const SegmentKey& key) {
  auto two = [](int v) { return (v < 10 ? "0" : "") + std::to_string(v); };
  return "a" + two(key.activity + 1) + "/p" + std::to_string(key.subject + 1) + "/s" +
         two(key.segment + 1) + ".txt";
}

std::optional<SegmentKey> classify_member(std::string_view path, const std::string& display_name) {
  std::vector<std::string_view> parts = split_path(path);
  while (!parts.empty() && parts.front() == ".") parts.erase(parts.begin());
  if (!parts.empty() && parts.front() == "data") parts.erase(parts.begin());
  if (parts.empty()) return std::nullopt;
  for (std::string_view part : parts)
    if (part.front() == '.' || part == "__MACOSX") return std::nullopt;  // .DS_Store, ._x
  if (parts.size() == 3 && ends_with(parts[2], ".txt")) {
    const int a = prefixed_number(parts[0], 'a', 2);
    const int p = prefixed_number(parts[1], 'p', 1);
    const int s = prefixed_number(parts[2].substr(0, parts[2].size() - 4), 's', 2);
    if (a >= 1 && a <= kNumActivities && p >= 1 && p <= kNumSubjects && s >= 1 &&
        s <= kSegmentsPerRecording)
      return SegmentKey{a - 1, p - 1, s - 1};
  }
  const std::string_view file = parts.back();
  const bool data_like = (ends_with(lower(file), ".txt") && !is_documentation(file)) ||
                         std::any_of(parts.begin(), parts.end(), looks_like_layout_part);
  if (!data_like) return std::nullopt;
  throw core::InputError(display_name, 0, "", std::string("unexpected member name; ") + kExpected);
}

}  // namespace isense::har::detail
