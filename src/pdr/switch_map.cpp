#include "isense/pdr/switch_map.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "isense/core/atomic_file.hpp"
#include "isense/core/error.hpp"

namespace isense::pdr {

namespace {
constexpr const char* kTypeNames[] = {"WS", "WT", "WZ", "ST"};

bool positive_definite(const Eigen::MatrixXd& c) {
  if (!c.allFinite() || (c - c.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1 + c.cwiseAbs().maxCoeff())) return false;
  const Eigen::LLT<Eigen::MatrixXd> llt(c);
  return llt.info() == Eigen::Success;
}
}  // namespace

const char* to_string(SwitchType t) { return kTypeNames[static_cast<int>(t)]; }

std::optional<SwitchType> switch_type_from_string(std::string_view name) {
  for (int i = 0; i < 4; ++i)
    if (name == kTypeNames[i]) return static_cast<SwitchType>(i);
  return std::nullopt;
}

double default_switch_variance(SwitchType t) { return t == SwitchType::kWS ? 0.01 : 0.04; }

void SwitchMap::Validate() const {
  if (dimension != 2 && dimension != 3) throw std::invalid_argument("switch map: dimension must be 2 or 3");
  if (!start.allFinite() || !std::isfinite(start_heading)) throw std::invalid_argument("switch map: non-finite start");
  for (std::size_t i = 0; i < locations.size(); ++i) {
    const SwitchLocation& l = locations[i];
    const std::string at = "switch map: location " + std::to_string(i);
    if (!l.mean.allFinite()) throw std::invalid_argument(at + ": non-finite mean");
    if (!positive_definite(l.covariance.topLeftCorner(dimension, dimension)))
      throw std::invalid_argument(at + ": covariance is not symmetric positive definite");
  }
}

std::optional<std::size_t> SwitchMap::nearest(SwitchType type, const Eigen::Vector3d& p) const {
  std::optional<std::size_t> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < locations.size(); ++i) {
    if (locations[i].type != type) continue;
    double d = 0;
    for (int k = 0; k < dimension; ++k) d += (locations[i].mean[k] - p[k]) * (locations[i].mean[k] - p[k]);
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}

SwitchMap parse_switch_map(std::string_view json_text, const std::string& name) {
  auto bad = [&](const std::string& field, const std::string& reason) -> core::InputError {
    return core::InputError(name, 0, field, reason);
  };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::parse_error& e) {
    throw core::InputError(name, 0, "", std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw bad("", "expected a JSON object");
  SwitchMap m;
  if (j.contains("dimension")) {
    if (!j["dimension"].is_number_integer()) throw bad("dimension", "must be 2 or 3");
    m.dimension = j["dimension"].get<int>();
  }
  if (m.dimension != 2 && m.dimension != 3) throw bad("dimension", "must be 2 or 3");
  if (!j.contains("switches") || !j["switches"].is_array()) throw bad("switches", "missing or not an array");
  const int d = m.dimension;
  if (j.contains("start")) {
    const nlohmann::json& st = j["start"];
    if (!st.is_array() || st.size() != static_cast<std::size_t>(d)) throw bad("start", "must be an array of " + std::to_string(d) + " numbers");
    for (int k = 0; k < d; ++k) {
      if (!st[static_cast<std::size_t>(k)].is_number()) throw bad("start", "must hold numbers");
      m.start[k] = st[static_cast<std::size_t>(k)].get<double>();
    }
    if (!m.start.allFinite()) throw bad("start", "must be finite");
  }
  if (j.contains("start_heading")) {
    if (!j["start_heading"].is_number() || !std::isfinite(j["start_heading"].get<double>()))
      throw bad("start_heading", "must be a finite number (rad)");
    m.start_heading = j["start_heading"].get<double>();
  }
  for (std::size_t i = 0; i < j["switches"].size(); ++i) {
    const nlohmann::json& s = j["switches"][i];
    const std::string f = "switches[" + std::to_string(i) + "]";
    if (!s.is_object()) throw bad(f, "expected an object");
    SwitchLocation l;
    if (!s.contains("type") || !s["type"].is_string()) throw bad(f + ".type", "missing (WS, WT, WZ or ST)");
    const auto t = switch_type_from_string(s["type"].get<std::string>());
    if (!t) throw bad(f + ".type", "unknown switch type \"" + s["type"].get<std::string>() + "\" (WS, WT, WZ or ST)");
    l.type = *t;
    if (!s.contains("mean") || !s["mean"].is_array() || s["mean"].size() != static_cast<std::size_t>(d))
      throw bad(f + ".mean", "must be an array of " + std::to_string(d) + " numbers");
    for (int k = 0; k < d; ++k) {
      if (!s["mean"][static_cast<std::size_t>(k)].is_number()) throw bad(f + ".mean", "must hold numbers");
      l.mean[k] = s["mean"][static_cast<std::size_t>(k)].get<double>();
    }
    l.covariance = Eigen::Matrix3d::Identity() * default_switch_variance(l.type);
    if (s.contains("covariance") && s.contains("variance")) throw bad(f, "give covariance or variance, not both");
    if (s.contains("variance")) {
      if (!s["variance"].is_number() || !(s["variance"].get<double>() > 0) || !std::isfinite(s["variance"].get<double>()))
        throw bad(f + ".variance", "must be a positive number");
      l.covariance = Eigen::Matrix3d::Identity() * s["variance"].get<double>();
    } else if (s.contains("covariance")) {
      const nlohmann::json& c = s["covariance"];
      if (!c.is_array() || c.size() != static_cast<std::size_t>(d))
        throw bad(f + ".covariance", "must be a " + std::to_string(d) + "x" + std::to_string(d) + " array");
      for (int r = 0; r < d; ++r) {
        const nlohmann::json& row = c[static_cast<std::size_t>(r)];
        if (!row.is_array() || row.size() != static_cast<std::size_t>(d))
          throw bad(f + ".covariance", "must be a " + std::to_string(d) + "x" + std::to_string(d) + " array");
        for (int k = 0; k < d; ++k) {
          if (!row[static_cast<std::size_t>(k)].is_number()) throw bad(f + ".covariance", "must hold numbers");
          l.covariance(r, k) = row[static_cast<std::size_t>(k)].get<double>();
        }
      }
    }
    if (!l.mean.allFinite()) throw bad(f + ".mean", "must be finite");
    if (!positive_definite(l.covariance.topLeftCorner(d, d)))
      throw bad(f + ".covariance", "must be symmetric positive definite");
    if (s.contains("label")) {
      if (!s["label"].is_string()) throw bad(f + ".label", "must be a string");
      l.label = s["label"].get<std::string>();
    }
    m.locations.push_back(std::move(l));
  }
  return m;
}

SwitchMap read_switch_map(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError(path.string(), 0, "", "cannot open");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_switch_map(ss.str(), path.string());
}

void write_switch_map(const std::filesystem::path& path, const SwitchMap& map) {
  map.Validate();
  const int d = map.dimension;
  nlohmann::json j = {{"dimension", map.dimension},
                      {"start", std::vector<double>(map.start.data(), map.start.data() + d)},
                      {"start_heading", map.start_heading},
                      {"switches", nlohmann::json::array()}};
  for (const SwitchLocation& l : map.locations) {
    nlohmann::json s = {{"type", to_string(l.type)}};
    s["mean"] = std::vector<double>(l.mean.data(), l.mean.data() + d);
    nlohmann::json c = nlohmann::json::array();
    for (int r = 0; r < d; ++r) {
      std::vector<double> row;
      for (int k = 0; k < d; ++k) row.push_back(l.covariance(r, k));
      c.push_back(row);
    }
    s["covariance"] = c;
    if (!l.label.empty()) s["label"] = l.label;
    j["switches"].push_back(s);
  }
  core::write_file_atomic(path, j.dump(1) + "\n");
}

}  // namespace isense::pdr
