#include "report/draw.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <plplot/plstream.h>

namespace isense::report::detail {
namespace {

// cmap0 layout: 0 page, 1 ink, 2 grid, 16… slots handed out by use_color.
constexpr int kInk = 1;
constexpr int kGrid = 2;
constexpr int kFirstSlot = 16;
constexpr int kSlots = 240;

// State of the page being drawn; render_to_file serializes pages, so one suffices.
double g_scale = 1.0;  // (width + height) / kReferencePerimeter: line widths only
int g_next_slot = 0;

// PLplot already sizes text and ticks in proportion to width + height; line widths are
// in device units, so they get the same factor, 1 at 800 × 600.
constexpr double kReferencePerimeter = 1400.0;
constexpr double kTextScale = 0.95;       // of PLplot's default character height
constexpr double kMarkerScale = 0.6;      // marker glyphs relative to text

struct ControlPoint {
  double t;
  Color c;
};

std::vector<ControlPoint> control_points(ColorMap map) {
  switch (map) {
    case ColorMap::kGray:
      return {{0.0, {0, 0, 0}}, {1.0, {255, 255, 255}}};
    case ColorMap::kViridis:
      return {{0.0, {68, 1, 84}},     {0.25, {59, 82, 139}},  {0.5, {33, 145, 140}},
              {0.75, {94, 201, 98}},  {1.0, {253, 231, 37}}};
    case ColorMap::kInferno:
      return {{0.0, {0, 0, 4}},      {0.2, {66, 10, 104}},  {0.4, {147, 38, 103}},
              {0.6, {221, 81, 58}},  {0.8, {252, 165, 10}}, {1.0, {252, 255, 164}}};
    case ColorMap::kBlues:
      return {{0.0, {247, 251, 255}}, {0.3, {198, 219, 239}}, {0.6, {107, 174, 214}},
              {0.85, {33, 113, 181}}, {1.0, {8, 48, 107}}};
  }
  return {{0.0, {0, 0, 0}}, {1.0, {255, 255, 255}}};
}

}  // namespace

std::string plain_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    out += ch;
    if (ch == '#') out += '#';
  }
  return out;
}

void begin_page(plstream& pls, const Figure& figure) {
  g_scale = (figure.width_px + figure.height_px) / kReferencePerimeter;
  g_next_slot = 0;
  pls.scmap0n(kFirstSlot + kSlots);
  pls.scol0(0, 255, 255, 255);
  pls.scol0(kInk, 0, 0, 0);
  pls.scol0(kGrid, 215, 215, 215);
  pls.adv(0);
  pls.schr(0.0, kTextScale);
  use_black(pls);
  pls.width(page_line_width(1.0));
}

double page_line_width(double w) { return w * g_scale; }

int use_color(plstream& pls, Color c, double alpha) {
  const int index = kFirstSlot + (g_next_slot++ % kSlots);
  pls.scol0a(index, c.r, c.g, c.b, alpha);
  pls.col0(index);
  return index;
}

void use_black(plstream& pls) { pls.col0(kInk); }

int plplot_line_style(LineStyle style) {
  switch (style) {
    case LineStyle::kDashed: return 3;   // 2 mm dash, 2 mm gap
    case LineStyle::kDotted: return 2;   // 1 mm dash, 1 mm gap
    case LineStyle::kDashDot: return 5;  // 2.5 mm, 1 mm, 1 mm, 1 mm
    case LineStyle::kSolid:
    case LineStyle::kNone: return 1;
  }
  return 1;
}

void set_line_style(plstream& pls, LineStyle style) { pls.lsty(plplot_line_style(style)); }

const char* marker_glyph(Marker marker) {
  switch (marker) {
    case Marker::kCircle: return "\u25CF";
    case Marker::kSquare: return "\u25FC";
    case Marker::kTriangle: return "\u25B2";
    case Marker::kDiamond: return "\u25C6";
    case Marker::kPlus: return "+";
    case Marker::kCross: return "\u00D7";
    case Marker::kStar: return "\u2605";
    case Marker::kDot: return "\u2022";
    case Marker::kNone: return "";
  }
  return "";
}

void draw_markers(plstream& pls, const std::vector<double>& x, const std::vector<double>& y,
                  Marker marker, double scale) {
  if (marker == Marker::kNone || x.empty()) return;
  pls.schr(0.0, kTextScale * kMarkerScale * scale);
  pls.string(static_cast<PLINT>(x.size()), x.data(), y.data(), marker_glyph(marker));
  pls.schr(0.0, kTextScale);
}

AxisRange padded(double lo, double hi, double fraction) {
  if (!(hi > lo)) {
    const double half = (lo == 0.0) ? 0.5 : 0.5 * std::abs(lo);
    return {lo - half, hi + half};
  }
  const double pad = fraction * (hi - lo);
  return {lo - pad, hi + pad};
}

void scale_text(plstream& pls, double factor) { pls.schr(0.0, kTextScale * factor); }

double text_height_mm(plstream& pls) {
  PLFLT def = 0.0, height = 0.0;
  pls.gchr(def, height);
  return height;
}

double text_width_mm(plstream& pls, std::string_view text) {
  std::size_t glyphs = 0;
  for (unsigned char ch : text) glyphs += (ch & 0xC0) != 0x80;  // UTF-8 lead bytes
  // An average DejaVu Sans letter, as cairo sizes it against PLplot's character height;
  // digits and '%' are wider (about 1.35 ×).
  return 0.62 * text_height_mm(pls) * static_cast<double>(glyphs);
}

namespace {

void set_viewport(plstream& pls, const AxesSpec& axes) {
  pls.vsta();
  PLFLT x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  pls.gvpd(x0, x1, y0, y1);
  PLFLT px0 = 0, px1 = 0, py0 = 0, py1 = 0;
  pls.gspa(px0, px1, py0, py1);
  const double page_w = px1 - px0, page_h = py1 - py0;
  x0 += axes.left_extra_mm / page_w;
  y0 += axes.bottom_extra_mm / page_h;
  x1 -= axes.right_reserve;
  if (axes.equal_aspect) {
    const double aspect = (axes.y.max - axes.y.min) / (axes.x.max - axes.x.min);
    const double w_mm = (x1 - x0) * page_w, h_mm = (y1 - y0) * page_h;
    if (h_mm > w_mm * aspect) {
      const double half = 0.5 * w_mm * aspect / page_h, mid = 0.5 * (y0 + y1);
      y0 = mid - half;
      y1 = mid + half;
    } else {
      const double half = 0.5 * h_mm / aspect / page_w, mid = 0.5 * (x0 + x1);
      x0 = mid - half;
      x1 = mid + half;
    }
  }
  pls.vpor(x0, x1, y0, y1);
  pls.wind(axes.x.min, axes.x.max, axes.y.min, axes.y.max);
}

}  // namespace

void draw_axes(plstream& pls, const Figure& figure, const AxesSpec& axes) {
  set_viewport(pls, axes);
  const std::string lx = axes.log_x ? "l" : "", ly = axes.log_y ? "l" : "";
  pls.width(page_line_width(0.8));
  if (axes.grid) {
    pls.col0(kGrid);
    pls.box(axes.numeric_x ? ("g" + lx).c_str() : "", 0.0, 0,
            axes.numeric_y ? ("g" + ly).c_str() : "", 0.0, 0);
  }
  use_black(pls);
  pls.width(page_line_width(1.0));
  pls.box(axes.numeric_x ? ("bcnst" + lx).c_str() : "bc", 0.0, 0,
          axes.numeric_y ? ("bcnst" + ly).c_str() : "bc", 0.0, 0);
  const double chr = text_height_mm(pls);
  if (!figure.title.empty()) pls.mtex("t", 2.0, 0.5, 0.5, plain_text(figure.title).c_str());
  const double x_disp = (axes.numeric_x ? 3.2 : 1.5) + axes.bottom_extra_mm / chr;
  const double y_disp = (axes.numeric_y ? 5.0 : 1.5) + axes.left_extra_mm / chr;
  if (!figure.x_label.empty())
    pls.mtex("b", x_disp, 0.5, 0.5, plain_text(figure.x_label).c_str());
  if (!figure.y_label.empty())
    pls.mtex("l", y_disp, 0.5, 0.5, plain_text(figure.y_label).c_str());
}

void draw_legend(plstream& pls, const std::vector<LegendEntry>& entries, LegendPosition where) {
  if (entries.empty()) return;
  const std::size_t n = entries.size();
  std::vector<PLINT> opts(n), text_colors(n, kInk), box_colors(n), box_patterns(n, 0),
      line_colors(n), line_styles(n), symbol_colors(n), symbol_numbers(n, 1);
  std::vector<PLFLT> box_scales(n, 0.8), box_widths(n, page_line_width(1.0)), line_widths(n),
      symbol_scales(n);
  std::vector<std::string> texts(n);
  std::vector<const char*> text_ptrs(n), symbols(n);
  for (std::size_t i = 0; i < n; ++i) {
    const LegendEntry& e = entries[i];
    const int color = use_color(pls, e.color);
    opts[i] = e.color_box ? PL_LEGEND_COLOR_BOX : 0;
    if (!e.color_box && e.line != LineStyle::kNone) opts[i] |= PL_LEGEND_LINE;
    if (!e.color_box && e.marker != Marker::kNone) opts[i] |= PL_LEGEND_SYMBOL;
    if (opts[i] == 0) opts[i] = PL_LEGEND_NONE;
    box_colors[i] = line_colors[i] = symbol_colors[i] = color;
    line_styles[i] = plplot_line_style(e.line);
    line_widths[i] = page_line_width(e.line_width);
    symbol_scales[i] = kMarkerScale * e.marker_scale;
    texts[i] = plain_text(e.text);
    text_ptrs[i] = texts[i].c_str();
    symbols[i] = marker_glyph(e.marker);
  }
  PLINT position = PL_POSITION_INSIDE | PL_POSITION_VIEWPORT;
  switch (where) {
    case LegendPosition::kTopRight: position |= PL_POSITION_TOP | PL_POSITION_RIGHT; break;
    case LegendPosition::kTopLeft: position |= PL_POSITION_TOP | PL_POSITION_LEFT; break;
    case LegendPosition::kBottomRight: position |= PL_POSITION_BOTTOM | PL_POSITION_RIGHT; break;
    case LegendPosition::kBottomLeft: position |= PL_POSITION_BOTTOM | PL_POSITION_LEFT; break;
  }
  PLFLT width = 0.0, height = 0.0;
  pls.lsty(1);
  pls.legend(&width, &height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, position, 0.02, 0.02,
             0.08, 0, kInk, 1, 0, 0, static_cast<PLINT>(n), opts.data(), 1.0, 0.85, 2.0, 0.0,
             text_colors.data(), text_ptrs.data(), box_colors.data(), box_patterns.data(),
             box_scales.data(), box_widths.data(), line_colors.data(), line_styles.data(),
             line_widths.data(), symbol_colors.data(), symbol_scales.data(),
             symbol_numbers.data(), symbols.data());
  pls.lsty(1);
  use_black(pls);
}

void use_color_map(plstream& pls, ColorMap map) {
  const std::vector<ControlPoint> points = control_points(map);
  std::vector<PLFLT> t, r, g, b;
  for (const ControlPoint& p : points) {
    t.push_back(p.t);
    r.push_back(p.c.r / 255.0);
    g.push_back(p.c.g / 255.0);
    b.push_back(p.c.b / 255.0);
  }
  pls.scmap1n(256);
  pls.scmap1l(true, static_cast<PLINT>(t.size()), t.data(), r.data(), g.data(), b.data());
}

Color color_map_at(ColorMap map, double t) {
  const std::vector<ControlPoint> points = control_points(map);
  t = std::clamp(t, 0.0, 1.0);
  std::size_t i = 1;
  while (i + 1 < points.size() && points[i].t < t) ++i;
  const ControlPoint& a = points[i - 1];
  const ControlPoint& b = points[i];
  const double u = (t - a.t) / (b.t - a.t);
  auto mix = [u](std::uint8_t p, std::uint8_t q) {
    return static_cast<std::uint8_t>(std::lround(p + u * (q - p)));
  };
  return {mix(a.c.r, b.c.r), mix(a.c.g, b.c.g), mix(a.c.b, b.c.b)};
}

void draw_color_bar(plstream& pls, AxisRange range, const std::string& label) {
  PLFLT x0 = 0, x1 = 0, y0 = 0, y1 = 0, wx0 = 0, wx1 = 0, wy0 = 0, wy1 = 0;
  pls.gvpd(x0, x1, y0, y1);
  pls.gvpw(wx0, wx1, wy0, wy1);
  pls.vpor(x1 + 0.025, x1 + 0.055, y0, y1);
  pls.wind(0.0, 1.0, range.min, range.max);
  std::array<PLFLT, 4> xs{0.0, 1.0, 1.0, 0.0};
  std::array<PLFLT, 4> ys{range.min, range.min, range.max, range.max};
  pls.gradient(4, xs.data(), ys.data(), 90.0);
  use_black(pls);
  pls.box("bc", 0.0, 0, "bcmtvi", 0.0, 0);  // outward ticks keep the colours clear
  if (!label.empty()) pls.mtex("r", 6.0, 0.5, 0.5, plain_text(label).c_str());
  pls.vpor(x0, x1, y0, y1);
  pls.wind(wx0, wx1, wy0, wy1);
}

}  // namespace isense::report::detail

namespace isense::report {

Color palette_color(std::size_t i) {
  static constexpr std::array<Color, 10> kTableau10{{{31, 119, 180},
                                                     {255, 127, 14},
                                                     {44, 160, 44},
                                                     {214, 39, 40},
                                                     {148, 103, 189},
                                                     {140, 86, 75},
                                                     {227, 119, 194},
                                                     {127, 127, 127},
                                                     {188, 189, 34},
                                                     {23, 190, 207}}};
  return kTableau10[i % kTableau10.size()];
}

}  // namespace isense::report
