#pragma once
/// Drawing pieces shared by the figures, on top of a PLplot stream: colours, text,
/// markers, line styles, the axes frame, legends, colour maps and colour bars.
/// Only called from inside render_to_file (under the PLplot mutex).
#include <string>
#include <string_view>
#include <vector>

#include "isense/report/figure.hpp"

class plstream;

namespace isense::report::detail {

/// PLplot reads '#' as an escape; doubling it makes user text literal.
std::string plain_text(std::string_view text);

/// Page set-up every figure starts with: white page, black ink, one viewport per page,
/// line widths scaled with the page as PLplot scales text (by width + height).
void begin_page(plstream& pls, const Figure& figure);

/// Line width for a relative width w, scaled to the page.
double page_line_width(double w);

/// Selects colour c (with opacity alpha) as the pen and returns its cmap0 index.
int use_color(plstream& pls, Color c, double alpha = 1.0);
void use_black(plstream& pls);

void set_line_style(plstream& pls, LineStyle style);
int plplot_line_style(LineStyle style);  ///< pllsty number, for legends
const char* marker_glyph(Marker marker);   ///< UTF-8 glyph centred on the point

/// Draws marker glyphs at (x[i], y[i]) in the current colour.
void draw_markers(plstream& pls, const std::vector<double>& x, const std::vector<double>& y,
                  Marker marker, double scale);

/// The axes of a figure: data window, log flags and layout requests.
struct AxesSpec {
  AxisRange x;                 ///< window in plotted units (log10 of the data on log axes)
  AxisRange y;
  bool log_x = false;
  bool log_y = false;
  bool equal_aspect = false;
  bool grid = true;
  bool numeric_x = true;       ///< false: box only, the caller labels the x axis
  bool numeric_y = true;
  double right_reserve = 0.0;  ///< fraction of the page width kept free on the right
  double left_extra_mm = 0.0;  ///< room for long category labels on the left
  double bottom_extra_mm = 0.0;  ///< … and below
};

/// Sets the viewport and window, draws grid, box, numeric labels, title and axis labels.
void draw_axes(plstream& pls, const Figure& figure, const AxesSpec& axes);

/// Padding of [lo, hi] by fraction of its span; a zero span becomes a unit interval.
AxisRange padded(double lo, double hi, double fraction);

/// One line of a legend.
struct LegendEntry {
  std::string text;
  Color color;
  LineStyle line = LineStyle::kNone;
  double line_width = 2.0;
  Marker marker = Marker::kNone;
  double marker_scale = 1.0;
  bool color_box = false;  ///< a filled swatch (bar charts)
};
void draw_legend(plstream& pls, const std::vector<LegendEntry>& entries, LegendPosition where);

/// Loads map into PLplot's continuous colour map (cmap1).
void use_color_map(plstream& pls, ColorMap map);
/// The colour map's colour at t ∈ [0, 1] (as PLplot interpolates it).
Color color_map_at(ColorMap map, double t);

/// A vertical colour bar for values in range, right of the current viewport, with an
/// optional label; restores viewport and window afterwards.
void draw_color_bar(plstream& pls, AxisRange range, const std::string& label);

/// Fraction of the page width draw_color_bar needs to the right of the axes.
constexpr double kColorBarReserve = 0.16;

/// Text height as factor × the page's normal text height (1 restores it).
void scale_text(plstream& pls, double factor);

/// Height of one line of the current text, in mm.
double text_height_mm(plstream& pls);
/// Rough width of text in mm (PLplot has no public string-width query).
double text_width_mm(plstream& pls, std::string_view text);

}  // namespace isense::report::detail
