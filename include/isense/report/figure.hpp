#pragma once
/// Vocabulary shared by every isense figure: the frame (size, title, axis labels),
/// colours, markers, line styles, colour maps and legend placement.
///
/// Every figure is a plain struct passed to one write_* function, which validates it,
/// renders it with PLplot and writes the file atomically; the format follows the
/// extension of the path (.svg or .png, case-insensitive). Text is plain UTF-8: no
/// markup is interpreted.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace isense::report {

/// An opaque sRGB colour.
struct Color {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  friend bool operator==(const Color&, const Color&) = default;
};

/// Colour number i (0-based, cycling) of the default qualitative palette (Tableau 10),
/// the one series take when they leave their colour unset.
Color palette_color(std::size_t i);

/// The glyph drawn at each data point.
enum class Marker { kNone, kCircle, kSquare, kTriangle, kDiamond, kPlus, kCross, kStar, kDot };

/// How a line is stroked; kNone draws no line (markers only).
enum class LineStyle { kSolid, kDashed, kDotted, kDashDot, kNone };

/// Continuous colour maps for images and heat maps, from low to high values.
enum class ColorMap {
  kGray,     ///< black → white
  kViridis,  ///< perceptually uniform dark blue → yellow
  kInferno,  ///< perceptually uniform black → yellow
  kBlues,    ///< white → dark blue (heat maps with text in the cells)
};

/// Where the legend box goes, inside the axes.
enum class LegendPosition { kTopRight, kTopLeft, kBottomRight, kBottomLeft };

/// A closed interval of an axis, in data units; min < max.
struct AxisRange {
  double min = 0.0;
  double max = 1.0;
};

/// What every figure has. Size is in pixels for PNG and in points (the SVG viewBox
/// units) for SVG; text, ticks and line widths grow with width + height.
struct Figure {
  int width_px = 800;   ///< 100 … 10000
  int height_px = 600;  ///< 100 … 10000
  std::string title;
  std::string x_label;
  std::string y_label;
};

}  // namespace isense::report
