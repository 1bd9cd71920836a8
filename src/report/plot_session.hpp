#pragma once
/// The one door to PLplot: a fresh stream per figure, rendered into a temporary
/// sibling of the output file and renamed into place, under a process-wide mutex.
///
/// PLplot keeps global state (the current stream, the driver table, the error
/// handlers, the C++ binding's stream count) and switches LC_NUMERIC while it draws,
/// so no two figures may render at once. Every isense PLplot call goes through
/// render_to_file; nothing else in the library may touch PLplot.
#include <filesystem>
#include <functional>

#include "isense/report/figure.hpp"

class plstream;

namespace isense::report::detail {

enum class Format { kSvg, kPng };

/// The format named by the extension of path (.svg or .png, any case); throws
/// std::invalid_argument naming the path otherwise.
Format format_for(const std::filesystem::path& path);

/// Draws one page with draw() on a new PLplot stream of figure.width_px ×
/// figure.height_px (pixels for PNG, points for SVG; an SVG also gets figure.title as
/// its <title>) and writes it to path atomically: the page goes to
/// "<path>.tmp.<pid>.<n>", PLplot closes that file, then it is renamed to path.
/// Creates missing parent directories. Errors PLplot reports (plabort, or plexit,
/// which would otherwise end the process) become std::runtime_error, as does a path
/// that cannot be written; in every failure the temporary is removed. Exceptions
/// thrown by draw propagate unchanged.
void render_to_file(const std::filesystem::path& path, const Figure& figure,
                    const std::function<void(plstream&)>& draw);

}  // namespace isense::report::detail
