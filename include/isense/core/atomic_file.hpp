#pragma once
/// Output files are written to a temporary sibling and renamed into place, so a reader
/// never sees a half-written file and a failed run leaves the old file intact.
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string_view>

namespace isense::core {

/// Calls writer on a stream to "<path>.tmp.<pid>", then renames it to path. Creates
/// missing parent directories. On any failure the temporary is removed and the error
/// (std::runtime_error naming the path) propagates.
void write_file_atomic(const std::filesystem::path& path,
                       const std::function<void(std::ostream&)>& writer);
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

}  // namespace isense::core
