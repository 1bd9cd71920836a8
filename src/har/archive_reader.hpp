#pragma once
/// Streams the regular-file members of a .zip / .tar / .tar.xz (any format and filter
/// libarchive knows) without unpacking to disk. Private to the har module.
#include <filesystem>
#include <functional>
#include <string_view>

namespace isense::har::detail {

/// Visits every regular-file member in archive order. `want(name)` decides whether the
/// member's bytes are needed; if so `take(name, bytes)` receives them (the view is valid
/// only during the call). Throws core::InputError naming the archive on any read error.
void for_each_archive_member(const std::filesystem::path& archive,
                             const std::function<bool(std::string_view name)>& want,
                             const std::function<void(std::string_view name,
                                                      std::string_view bytes)>& take);

}  // namespace isense::har::detail
