// Scenario presets: the outdoor line (Fig. 5.2), the sports hall (Fig. 5.3, laid out so
// Table 5.1's lengths hold), the two-floor building (Table 5.10) and the spiral stairs
// (Sec. 5.4.2). Layout reasoning: docs/pdr_simulator.md.
#include "isense/pdr/scenario.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "isense/core/error.hpp"

namespace isense::pdr {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kStopS = 4;   // "stop": a few seconds standing on the mark
constexpr double kFinalS = 5;  // each experiment ends standing on a WS point

void add(SwitchMap& map, SwitchType type, double x, double y, double z, const std::string& label) {
  SwitchLocation l;
  l.type = type;
  l.mean = Eigen::Vector3d(x, y, z);
  l.covariance = default_switch_variance(type) * Eigen::Matrix3d::Identity();
  l.label = label;
  map.locations.push_back(l);
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// ---- Outdoor line, experiments 1-4 (Sec. 5.2, Fig. 5.2) ----
SwitchMap outdoor_map() {
  SwitchMap m;
  for (double x : {0.0, 16.5, 49.5, 66.0}) add(m, SwitchType::kWS, x, 0, 0, fmt::format("x{}", x));
  for (double x : {33.0, 66.0}) add(m, SwitchType::kWT, x, 0, 0, fmt::format("+{}", x));
  return m;
}

Scenario outdoor(int exp) {
  Scenario s;
  s.name = fmt::format("exp{}", exp);
  s.map = outdoor_map();
  auto stop_at = [&](double x) {
    s.legs.push_back(walk_to(x, 0));
    s.legs.push_back(stand_for(kStopS));
  };
  auto turn_back_at = [&](double x) {
    s.legs.push_back(walk_to(x, 0));
    s.legs.push_back(turn_by(kPi));
  };
  switch (exp) {
    case 1:
      s.description = "outdoor line: start (0,0), stop at 16.5, 49.5, 66";
      stop_at(16.5), stop_at(49.5), stop_at(66);
      s.nominal_length_m = 66;
      break;
    case 2:
      s.description = "outdoor line: start (0,0), stop at 16.5, turn back at 33, stop at 16.5, 0";
      stop_at(16.5), turn_back_at(33), stop_at(16.5), stop_at(0);
      s.nominal_length_m = 66;
      break;
    case 3:
      s.description = "outdoor line: start (0,0), stop at 16.5, 49.5, turn back at 66, stop at 49.5, 16.5, 0";
      stop_at(16.5), stop_at(49.5), turn_back_at(66), stop_at(49.5), stop_at(16.5), stop_at(0);
      s.nominal_length_m = 132;
      break;
    default:
      s.description = "outdoor line: start (0,0), stop at 49.5, turn back at 66, stop at 16.5, 0";
      stop_at(49.5), turn_back_at(66), stop_at(16.5), stop_at(0);
      s.nominal_length_m = 132;
      break;
  }
  s.legs.back().duration_s = kFinalS;
  s.magnetic_disturbances.push_back({Eigen::Vector3d(41.0, 1.5, 0.5), 1.5, Eigen::Vector3d(0, 12, -8)});  // a lamp post
  return s;
}

// ---- Sports hall, experiments 5-11 (Fig. 5.3) ----
struct Shape {
  std::vector<Eigen::Vector2d> corners;  // counter-clockwise, corners[0] the start
  std::string tag;
};

const Shape& big_rectangle() {
  static const Shape s{{{0, 0}, {24, 0}, {24, 13}, {0, 13}}, "R24x13"};
  return s;
}
const Shape& small_rectangle() {
  static const Shape s{{{30, 0}, {39, 0}, {39, 6}, {30, 6}}, "R9x6"};
  return s;
}
// Bounding box 30 × 15.1 (perimeter 90.2) with a 6 m wide, 3 m deep notch: 96.2 m.
const Shape& polygon() {
  static const Shape s{{{-3, -3}, {27, -3}, {27, 12.1}, {15, 12.1}, {15, 9.1}, {9, 9.1}, {9, 12.1}, {-3, 12.1}}, "P"};
  return s;
}
const std::vector<Eigen::Vector2d>& polygon_stops() {
  static const std::vector<Eigen::Vector2d> p{{12, -3}, {27, 4.55}, {12, 9.1}};
  return p;
}
Eigen::Vector2d circle_point(double angle) {
  return {kHallCircleCenterX + kHallCircleRadius * std::cos(angle), kHallCircleCenterY + kHallCircleRadius * std::sin(angle)};
}

void add_corners(SwitchMap& m, const Shape& s) {
  for (std::size_t i = 0; i < s.corners.size(); ++i)
    add(m, SwitchType::kWT, s.corners[i].x(), s.corners[i].y(), 0, fmt::format("{}-c{}", s.tag, i + 1));
}

std::vector<MagneticDisturbance> hall_disturbances() {
  return {{Eigen::Vector3d(24.8, 13.6, 1.0), 1.5, Eigen::Vector3d(-10, 10, 5)},   // steel column
          {Eigen::Vector3d(37.0, 10.0, 0.5), 1.2, Eigen::Vector3d(8, 0, -6)}};   // radiator by the circle
}

// Laps around a shape, standing for kStopS at each of `stops` (points on its sides).
Scenario laps(const Shape& shape, int laps, const std::vector<Eigen::Vector2d>& stops) {
  Scenario s;
  s.start = Eigen::Vector3d(shape.corners[0].x(), shape.corners[0].y(), 0);
  const std::size_t n = shape.corners.size();
  for (int lap = 0; lap < laps; ++lap) {
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d a = shape.corners[i], b = shape.corners[(i + 1) % n];
      std::vector<std::pair<double, Eigen::Vector2d>> on_side;
      for (const auto& st : stops) {
        const Eigen::Vector2d ab = b - a, as = st - a;
        const double along = as.dot(ab) / ab.squaredNorm();
        if (along > 0 && along < 1 && std::abs(ab.x() * as.y() - ab.y() * as.x()) < 1e-9) on_side.emplace_back(along, st);
      }
      std::sort(on_side.begin(), on_side.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
      for (const auto& [along, st] : on_side) {
        s.legs.push_back(walk_to(st.x(), st.y()));
        s.legs.push_back(stand_for(kStopS));
      }
      s.legs.push_back(walk_to(b.x(), b.y()));
    }
  }
  s.legs.push_back(stand_for(kFinalS));
  add_corners(s.map, shape);
  add(s.map, SwitchType::kWS, shape.corners[0].x(), shape.corners[0].y(), 0, shape.tag + "-start");
  for (std::size_t i = 0; i < stops.size(); ++i)
    add(s.map, SwitchType::kWS, stops[i].x(), stops[i].y(), 0, fmt::format("{}-stop{}", shape.tag, i + 1));
  s.whole_map = sports_hall_map(false);
  s.magnetic_disturbances = hall_disturbances();
  return s;
}

Scenario hall(int exp) {
  Scenario s;
  const std::vector<Eigen::Vector2d> none, big_mid{{12, 0}}, small_mid{{34.5, 0}};
  switch (exp) {
    case 5:
      s = laps(big_rectangle(), 3, none);
      s.description = "sports hall: three laps on the 24 m x 13 m rectangle";
      s.nominal_length_m = 222;
      break;
    case 6:
      s = laps(big_rectangle(), 3, big_mid);
      s.description = "sports hall: three laps on the 24 m x 13 m rectangle, stopping at the midpoint of the longer side";
      s.nominal_length_m = 222;
      break;
    case 7:
      s = laps(small_rectangle(), 3, none);
      s.description = "sports hall: three laps on the 9 m x 6 m rectangle";
      s.nominal_length_m = 90;
      break;
    case 8:
      s = laps(small_rectangle(), 3, small_mid);
      s.description = "sports hall: three laps on the 9 m x 6 m rectangle, stopping at the midpoint of the longer side";
      s.nominal_length_m = 90;
      break;
    case 9: {
      const Eigen::Vector2d bottom = circle_point(-kPi / 2), top = circle_point(kPi / 2);
      s.description = "sports hall: three laps on the 3.6 m circle, stopping at the endpoints of the diameter";
      s.start = Eigen::Vector3d(bottom.x(), bottom.y(), 0);
      for (int half = 0; half < 6; ++half) {
        s.legs.push_back(arc_leg(kHallCircleCenterX, kHallCircleCenterY, kPi, 0));
        s.legs.push_back(stand_for(kStopS));
      }
      s.legs.back().duration_s = kFinalS;
      add(s.map, SwitchType::kWS, bottom.x(), bottom.y(), 0, "C-bottom");
      add(s.map, SwitchType::kWS, top.x(), top.y(), 0, "C-top");
      s.whole_map = sports_hall_map(false);
      s.magnetic_disturbances = hall_disturbances();
      s.nominal_length_m = 33.9;
      break;
    }
    case 10:
      s = laps(polygon(), 1, none);
      s.description = "sports hall: one lap on the rectilinear polygon";
      s.nominal_length_m = 96.2;
      break;
    default:
      s = laps(polygon(), 1, polygon_stops());
      s.description = "sports hall: one lap on the rectilinear polygon, stopping at three points";
      s.nominal_length_m = 96.2;
      break;
  }
  s.name = fmt::format("exp{}", exp);
  return s;
}

// ---- Two floors of the EE building, Sec. 5.4.1 and Table 5.10 ----
Scenario building() {
  Scenario s;
  s.name = "building3d";
  s.description = "two floors of the EE building (Sec. 5.4.1): down two flights, along the lower corridor, up two flights";
  s.legs = {walk_to(29.40, 0, 0),         stairs_to(32.78, 0, -2.08),   walk_to(32.78, 1.30, -2.08),
            stairs_to(29.40, 1.30, -4.16), walk_to(0.90, 0, -4.16),      walk_to(0.90, -3.00, -4.16),
            walk_to(-1.20, -4.50, -4.16),  stairs_to(-0.90, -9.10, -2.08), walk_to(1.50, -9.10, -2.08),
            stairs_to(1.50, -4.20, 0),     walk_to(0, -2.40, 0),          walk_to(0, 0, 0),
            turn_by(-kPi / 2),             stand_for(kFinalS)};
  s.map.dimension = 3;
  add(s.map, SwitchType::kWS, 0, 0, 0, "start/end");
  const double wt[10][3] = {{0, 0, 0},           {32.78, 0, -2.08},     {32.78, 1.30, -2.08}, {0.90, 0, -4.16},
                            {0.90, -3.00, -4.16}, {-1.20, -4.50, -4.16}, {-0.90, -9.10, -2.08}, {1.50, -9.10, -2.08},
                            {1.50, -4.20, 0},     {0, -2.40, 0}};
  const double wz[6][3] = {{29.40, 0, 0},         {29.40, 1.30, -4.16},  {-1.20, -4.50, -4.16},
                           {1.50, -4.20, 0},      {-0.90, -9.10, -2.08}, {1.50, -9.10, -2.08}};
  for (int i = 0; i < 10; ++i) add(s.map, SwitchType::kWT, wt[i][0], wt[i][1], wt[i][2], fmt::format("WT{}", i + 1));
  for (int i = 0; i < 6; ++i) add(s.map, SwitchType::kWZ, wz[i][0], wz[i][1], wz[i][2], fmt::format("WZ{}", i + 1));
  s.magnetic_disturbances = {{Eigen::Vector3d(31.0, 0.65, -1.0), 1.5, Eigen::Vector3d(0, 15, -10)},  // stair railings
                             {Eigen::Vector3d(15.0, 0.6, -3.2), 2.0, Eigen::Vector3d(10, 5, 0)}};    // lower corridor
  s.nominal_length_m = planned_length(s);
  return s;
}

// ---- Spiral stairs, Sec. 5.4.2 ----
constexpr double kSpiralRadius = 0.8;   // walking line of a fire-escape spiral: 0.28 m treads
constexpr int kSpiralRisers = 18;       // per storey, one full turn
constexpr int kSpiralStoreys = 8;

Scenario spiral() {
  Scenario s;
  s.name = "spiral-stairs";
  s.description = "eight storeys up a fire-escape spiral stair (Sec. 5.4.2), one turn of 18 risers per storey";
  const double storey = kSpiralRisers * s.stair_rise_m, top = kSpiralStoreys * storey;
  const double sweep = 2 * kPi * kSpiralStoreys;
  s.legs = {arc_leg(0, kSpiralRadius, sweep, top, Activity::kStairs), stand_for(kFinalS)};
  s.map.dimension = 3;
  add(s.map, SwitchType::kWS, 0, 0, 0, "bottom");
  add(s.map, SwitchType::kWS, 0, 0, top, "top");
  for (int i = 0; i < 80; ++i) {
    const double f = (i + 0.5) / 80, a = -kPi / 2 + sweep * f;
    add(s.map, SwitchType::kST, kSpiralRadius * std::cos(a), kSpiralRadius + kSpiralRadius * std::sin(a), top * f,
        fmt::format("ST{}", i + 1));
  }
  for (int k = 0; k < kSpiralStoreys; ++k)  // steel landing doors beside the stair
    s.magnetic_disturbances.push_back(
        {Eigen::Vector3d(kSpiralRadius + 1.2, kSpiralRadius, storey * k + 1.0), 1.0, Eigen::Vector3d(0, 10, -5)});
  s.nominal_length_m = planned_length(s);
  return s;
}

}  // namespace

Leg walk_to(double x, double y, double z) {
  Leg l;
  l.activity = Activity::kWalking;
  l.end = Eigen::Vector3d(x, y, z);
  return l;
}

Leg stairs_to(double x, double y, double z) {
  Leg l = walk_to(x, y, z);
  l.activity = Activity::kStairs;
  return l;
}

Leg arc_leg(double cx, double cy, double sweep_rad, double z_end, Activity activity) {
  Leg l;
  l.activity = activity;
  l.arc_center = Eigen::Vector2d(cx, cy);
  l.arc_sweep_rad = sweep_rad;
  l.end = Eigen::Vector3d(0, 0, z_end);
  return l;
}

Leg stand_for(double seconds) {
  Leg l;
  l.activity = Activity::kStanding;
  l.duration_s = seconds;
  return l;
}

Leg turn_by(double radians) {
  Leg l;
  l.activity = Activity::kTurning;
  l.turn_rad = radians;
  return l;
}

void Scenario::Validate() const {
  const std::string at = "scenario " + name;
  if (legs.empty()) throw std::invalid_argument(at + ": no legs");
  if (!start.allFinite()) throw std::invalid_argument(at + ": start is not finite");
  if (!(stair_rise_m > 0) || !std::isfinite(stair_rise_m)) throw std::invalid_argument(at + ": stair_rise_m must be > 0");
  if (!(nominal_length_m >= 0) || !std::isfinite(nominal_length_m))
    throw std::invalid_argument(at + ": nominal_length_m must be >= 0");
  Eigen::Vector3d p = start;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const Leg& l = legs[i];
    const std::string li = fmt::format("{}: leg {}", at, i);
    switch (l.activity) {
      case Activity::kStanding:
        if (!(l.duration_s >= 0) || !std::isfinite(l.duration_s)) throw std::invalid_argument(li + ": duration_s must be >= 0");
        break;
      case Activity::kTurning:
        if (!std::isfinite(l.turn_rad)) throw std::invalid_argument(li + ": turn_rad is not finite");
        break;
      case Activity::kWalking:
      case Activity::kStairs: {
        if (!l.end.allFinite()) throw std::invalid_argument(li + ": end is not finite");
        if (l.arc_center) {
          if (!l.arc_center->allFinite() || !std::isfinite(l.arc_sweep_rad) || l.arc_sweep_rad == 0)
            throw std::invalid_argument(li + ": arc needs a finite centre and a non-zero sweep");
          const Eigen::Vector2d r = p.head<2>() - *l.arc_center;
          if (r.norm() < 1e-6) throw std::invalid_argument(li + ": arc starts at its centre");
          const double a = std::atan2(r.y(), r.x()) + l.arc_sweep_rad;
          p = Eigen::Vector3d(l.arc_center->x() + r.norm() * std::cos(a), l.arc_center->y() + r.norm() * std::sin(a), l.end.z());
        } else {
          if ((l.end - p).head<2>().norm() < 1e-6) throw std::invalid_argument(li + ": no horizontal motion");
          p = l.end;
        }
        break;
      }
    }
  }
  for (std::size_t i = 0; i < magnetic_disturbances.size(); ++i) {
    const auto& d = magnetic_disturbances[i];
    if (!d.center.allFinite() || !d.field_ut.allFinite() || !(d.radius_m > 0) || !std::isfinite(d.radius_m))
      throw std::invalid_argument(fmt::format("{}: magnetic disturbance {}: needs finite values and radius > 0", at, i));
  }
  map.Validate();
  if (!whole_map.locations.empty()) whole_map.Validate();
}

double planned_length(const Scenario& s) {
  double total = 0;
  Eigen::Vector3d p = s.start;
  for (const Leg& l : s.legs) {
    if (l.activity != Activity::kWalking && l.activity != Activity::kStairs) continue;
    if (l.arc_center) {
      const Eigen::Vector2d r = p.head<2>() - *l.arc_center;
      const double a = std::atan2(r.y(), r.x()) + l.arc_sweep_rad;
      total += std::hypot(r.norm() * l.arc_sweep_rad, l.end.z() - p.z());
      p = Eigen::Vector3d(l.arc_center->x() + r.norm() * std::cos(a), l.arc_center->y() + r.norm() * std::sin(a), l.end.z());
    } else {
      total += (l.end - p).norm();
      p = l.end;
    }
  }
  return total;
}

std::vector<std::string> scenario_names() {
  std::vector<std::string> n;
  for (int i = 1; i <= 11; ++i) n.push_back(fmt::format("exp{}", i));
  n.emplace_back("building3d");
  n.emplace_back("spiral-stairs");
  return n;
}

Scenario scenario_preset(std::string_view name) {
  const std::string key = lower(name);
  for (int i = 1; i <= 11; ++i)
    if (key == fmt::format("exp{}", i)) return i <= 4 ? outdoor(i) : hall(i);
  if (key == "building3d") return building();
  if (key == "spiral-stairs") return spiral();
  std::string have;
  for (const auto& n : scenario_names()) have += (have.empty() ? "" : ", ") + n;
  throw core::OptionError("scenario", "unknown scenario '" + std::string(name) + "' (have " + have + ")");
}

SwitchMap sports_hall_map(bool circle_wt_points) {
  SwitchMap m;
  add_corners(m, big_rectangle());
  add_corners(m, small_rectangle());
  add_corners(m, polygon());
  add(m, SwitchType::kWS, 0, 0, 0, "R24x13-start");
  add(m, SwitchType::kWS, 12, 0, 0, "R24x13-mid");
  add(m, SwitchType::kWS, 30, 0, 0, "R9x6-start");
  add(m, SwitchType::kWS, 34.5, 0, 0, "R9x6-mid");
  const Eigen::Vector2d bottom = circle_point(-kPi / 2), top = circle_point(kPi / 2);
  add(m, SwitchType::kWS, bottom.x(), bottom.y(), 0, "C-bottom");
  add(m, SwitchType::kWS, top.x(), top.y(), 0, "C-top");
  add(m, SwitchType::kWS, -3, -3, 0, "P-start");
  const auto& stops = polygon_stops();
  for (std::size_t i = 0; i < stops.size(); ++i)
    add(m, SwitchType::kWS, stops[i].x(), stops[i].y(), 0, fmt::format("P-stop{}", i + 1));
  if (circle_wt_points) add_circle_wt_points(m, Eigen::Vector2d(kHallCircleCenterX, kHallCircleCenterY), kHallCircleRadius, 36);
  return m;
}

void add_circle_wt_points(SwitchMap& map, const Eigen::Vector2d& center, double radius, int count) {
  if (count <= 0) throw core::OptionError("count", "must be > 0");
  if (!(radius > 0) || !std::isfinite(radius)) throw core::OptionError("radius", "must be > 0");
  for (int i = 0; i < count; ++i) {
    const double a = -kPi / 2 + 2 * kPi * i / count;
    add(map, SwitchType::kWT, center.x() + radius * std::cos(a), center.y() + radius * std::sin(a), 0,
        fmt::format("C-wt{}", i + 1));
  }
}

}  // namespace isense::pdr
