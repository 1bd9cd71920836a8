#pragma once
/// Test helpers for the report module: a scratch directory, and checks of written PNG
/// and SVG files (signature, IHDR size, SVG root size, <title>, element counts).
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdlib>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "isense/report/bar_chart.hpp"
#include "isense/report/overlay.hpp"

namespace isense::report::testing {

namespace fs = std::filesystem;

/// A fresh directory per test, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "isense_report_XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

  /// Names of the files left in the directory that look like temporaries.
  std::vector<std::string> temporaries() const {
    std::vector<std::string> found;
    for (const auto& entry : fs::recursive_directory_iterator(path_)) {
      const std::string name = entry.path().filename().string();
      if (name.find(".tmp.") != std::string::npos) found.push_back(name);
    }
    return found;
  }

 private:
  fs::path path_;
};

inline std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline std::size_t count_of(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) {
    ++n;
  }
  return n;
}

inline std::uint32_t big_endian_u32(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

/// A PNG file: the 8-byte signature, then an IHDR chunk with the expected size.
inline void expect_png(const fs::path& path, int width, int height) {
  const std::string bytes = read_bytes(path);
  ASSERT_GE(bytes.size(), 24u) << path;
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << path;
  EXPECT_EQ(bytes.substr(12, 4), "IHDR") << path;
  EXPECT_EQ(big_endian_u32(bytes, 16), static_cast<std::uint32_t>(width)) << path;
  EXPECT_EQ(big_endian_u32(bytes, 20), static_cast<std::uint32_t>(height)) << path;
}

/// An SVG document of the expected size with the title (as written, XML-escaped by
/// the caller if needed) and at least min_paths drawn paths.
inline void expect_svg(const fs::path& path, int width, int height, const std::string& title,
                       std::size_t min_paths = 1) {
  const std::string svg = read_bytes(path);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u) << path;
  const std::string size = "width=\"" + std::to_string(width) + "pt\" height=\"" +
                           std::to_string(height) + "pt\" viewBox=\"0 0 " +
                           std::to_string(width) + " " + std::to_string(height) + "\"";
  EXPECT_NE(svg.find(size), std::string::npos) << path << " lacks " << size;
  if (!title.empty()) {
    EXPECT_EQ(count_of(svg, "<title>" + title + "</title>"), 1u) << path;
  }
  EXPECT_GE(count_of(svg, "<path"), min_paths) << path;
  EXPECT_NE(svg.find("</svg>"), std::string::npos) << path << " is not closed";
}

/// Either check, by the extension of path.
inline void expect_figure(const fs::path& path, int width, int height, const std::string& title,
                          std::size_t min_paths = 1) {
  ASSERT_TRUE(fs::is_regular_file(path)) << path;
  if (path.extension() == ".png") {
    expect_png(path, width, height);
  } else {
    expect_svg(path, width, height, title, min_paths);
  }
}

/// Runs f, expecting std::invalid_argument whose message names field.
template <typename F>
void expect_invalid(F&& f, const std::string& field) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one naming " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos)
        << "message \"" << e.what() << "\" does not name " << field;
  }
}

/// Layers and series from their required parts (the rest keeps its defaults).
inline PointLayer points_layer(std::string name, core::PointSet points) {
  PointLayer layer;
  layer.name = std::move(name);
  layer.points = std::move(points);
  return layer;
}
inline PolylineLayer curve_layer(std::string name, core::PointSet vertices, bool closed) {
  PolylineLayer layer;
  layer.name = std::move(name);
  layer.vertices = std::move(vertices);
  layer.closed = closed;
  return layer;
}
inline BarSeries bar_series(std::string name, std::vector<double> values,
                            std::vector<double> errors) {
  BarSeries series;
  series.name = std::move(name);
  series.values = std::move(values);
  series.errors = std::move(errors);
  return series;
}

/// The two output formats, for parameterized tests.
inline const std::vector<std::string>& formats() {
  static const std::vector<std::string> kFormats{"png", "svg"};
  return kFormats;
}

}  // namespace isense::report::testing
