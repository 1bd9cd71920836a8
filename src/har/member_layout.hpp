#pragma once
/// Recognises the data set's file names aNN/pK/sMM.txt (inside a directory or an
/// archive) and tells data from obvious non-data. Private to the har module.
#include <optional>
#include <string>
#include <string_view>

namespace isense::har::detail {

/// 0-based identity of one segment file.
struct SegmentKey {
  int activity = 0;
  int subject = 0;
  int segment = 0;
  auto operator<=>(const SegmentKey&) const = default;
};

/// "aNN/pK/sMM.txt" for a key.
std::string member_name(const SegmentKey& key);

/// Classifies a relative path ('/' separators). Leading "./" and one leading "data/"
/// are dropped. Returns the key for a data file, std::nullopt for obvious non-data
/// (hidden files such as .DS_Store, __MACOSX/, README/LICENSE, files that are neither
/// .txt nor inside aNN/pK folders). Throws core::InputError(display_name) for a member
/// that looks like data but breaks the layout (a01/p9/s01.txt, a20/..., s1.txt, ...).
std::optional<SegmentKey> classify_member(std::string_view relative_path,
                                          const std::string& display_name);

}  // namespace isense::har::detail
