// The echo log: one CSV line per echo (include/isense/sonar/scan.hpp).
#include "isense/sonar/scan.hpp"

#include "core/text_fields.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <string>
#include <string_view>

#include "isense/core/atomic_file.hpp"
#include "isense/core/csv.hpp"
#include "isense/core/error.hpp"

namespace isense::sonar {
namespace {

constexpr std::string_view kColumns[] = {"time_s", "robot_x", "robot_y", "robot_theta", "tx", "rx", "tx_x",
                                         "tx_y", "tx_angle", "rx_x", "rx_y", "rx_angle", "beamwidth_deg", "range_m"};
constexpr std::size_t kNumColumns = std::size(kColumns);

std::string header_line() {
  std::string h;
  for (const auto c : kColumns) h += (h.empty() ? "" : ",") + std::string(c);
  return h;
}

using core::text::trim;

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> f;
  core::text::split(line, ',', f, trim);
  return f;
}

int parse_id(std::string_view s, const std::string& file, std::size_t line, const char* field) {
  int v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) throw core::InputError(file, line, field, "not an integer: '" + std::string(s) + "'");
  if (v < 0) throw core::InputError(file, line, field, "transducer ids are >= 0");
  return v;
}

Echo parse_echo(const std::vector<std::string_view>& f, const std::string& file, std::size_t line) {
  auto num = [&](std::size_t i) { return core::parse_double(f[i], file, line, std::string(kColumns[i])); };
  Echo e;
  e.time_s = num(0);
  e.robot_x = num(1);
  e.robot_y = num(2);
  e.robot_theta = num(3);
  e.tx = parse_id(f[4], file, line, "tx");
  e.rx = parse_id(f[5], file, line, "rx");
  e.tx_x = num(6);
  e.tx_y = num(7);
  e.tx_angle = num(8);
  e.rx_x = num(9);
  e.rx_y = num(10);
  e.rx_angle = num(11);
  e.beamwidth_deg = num(12);
  e.range_m = num(13);
  if (!(e.beamwidth_deg > 0 && e.beamwidth_deg < 180)) throw core::InputError(file, line, "beamwidth_deg", "must be in (0, 180) degrees");
  if (!(e.range_m > 0)) throw core::InputError(file, line, "range_m", "must be > 0");
  return e;
}

// A transducer id keeps one mounting through the file: a different one means the log mixes
// arrays or the columns are shifted.
void check_mount(std::map<int, std::array<double, 3>>& mounts, int id, std::array<double, 3> m, const std::string& file,
                 std::size_t line, const char* field) {
  const auto [it, inserted] = mounts.emplace(id, m);
  if (!inserted && it->second != m)
    throw core::InputError(file, line, field, "transducer " + std::to_string(id) + " has a different mounting than earlier in the file");
}

}  // namespace

std::vector<Echo> read_scans_csv(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError(file, 0, "", "cannot open");
  std::vector<Echo> echoes;
  std::map<int, std::array<double, 3>> mounts;
  std::string text;
  std::size_t line = 0;
  bool header = false;
  while (std::getline(in, text)) {
    ++line;
    const std::string_view s = trim(text);
    if (s.empty() || s.front() == '#') continue;
    const auto f = split(s);
    if (!header) {
      if (f.size() != kNumColumns) throw core::InputError(file, line, "header", "expected " + header_line());
      for (std::size_t i = 0; i < kNumColumns; ++i)
        if (f[i] != kColumns[i]) throw core::InputError(file, line, std::string(f[i]), "expected column '" + std::string(kColumns[i]) + "'");
      header = true;
      continue;
    }
    if (f.size() != kNumColumns)
      throw core::InputError(file, line, f.size() < kNumColumns ? std::string(kColumns[f.size()]) : "",
                             f.size() < kNumColumns ? "missing field" : "more than " + std::to_string(kNumColumns) + " fields");
    Echo e = parse_echo(f, file, line);
    if (!echoes.empty() && e.time_s < echoes.back().time_s) throw core::InputError(file, line, "time_s", "time goes backwards");
    check_mount(mounts, e.tx, {e.tx_x, e.tx_y, e.tx_angle}, file, line, "tx");
    check_mount(mounts, e.rx, {e.rx_x, e.rx_y, e.rx_angle}, file, line, "rx");
    echoes.push_back(e);
  }
  if (!header) throw core::InputError(file, 0, "header", "empty file; expected " + header_line());
  return echoes;
}

void write_scans_csv(const std::filesystem::path& path, const std::vector<Echo>& echoes) {
  core::write_file_atomic(path, [&](std::ostream& out) {
    out << header_line() << '\n';
    char buf[32];
    auto put = [&](double v, char end) {
      const auto r = std::to_chars(buf, buf + sizeof buf, v);
      out.write(buf, r.ptr - buf);
      out.put(end);
    };
    for (const Echo& e : echoes) {
      put(e.time_s, ',');
      put(e.robot_x, ',');
      put(e.robot_y, ',');
      put(e.robot_theta, ',');
      out << e.tx << ',' << e.rx << ',';
      put(e.tx_x, ',');
      put(e.tx_y, ',');
      put(e.tx_angle, ',');
      put(e.rx_x, ',');
      put(e.rx_y, ',');
      put(e.rx_angle, ',');
      put(e.beamwidth_deg, ',');
      put(e.range_m, '\n');
    }
  });
}

}  // namespace isense::sonar
