#include "isense/pdr/truth_io.hpp"

#include "core/text_fields.hpp"

#include <fmt/format.h>

#include <fstream>
#include <string>
#include <vector>

#include "isense/core/atomic_file.hpp"
#include "isense/core/csv.hpp"
#include "isense/core/error.hpp"

namespace isense::pdr {

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string_view> views;
  core::text::split(line, ',', views, core::text::trim);
  return {views.begin(), views.end()};
}
}  // namespace

Truth read_truth_csv(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw core::InputError(file, 0, "", "cannot open");
  std::string line;
  std::size_t line_no = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    header = split(line);
    break;
  }
  if (header.empty()) throw core::InputError(file, line_no, "", "no header line (time,x,y,z[,activity])");
  int col[5] = {-1, -1, -1, -1, -1};
  const char* names[5] = {"time", "x", "y", "z", "activity"};
  for (std::size_t i = 0; i < header.size(); ++i)
    for (int k = 0; k < 5; ++k)
      if (header[i] == names[k]) col[k] = static_cast<int>(i);
  for (int k = 0; k < 3; ++k)
    if (col[k] < 0) throw core::InputError(file, line_no, names[k], "missing column");
  std::vector<double> t, x, y, z;
  std::vector<Activity> act;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    const auto f = split(line);
    if (f.size() != header.size())
      throw core::InputError(file, line_no, "", fmt::format("{} fields, header has {}", f.size(), header.size()));
    t.push_back(core::parse_double(f[static_cast<std::size_t>(col[0])], file, line_no, "time"));
    x.push_back(core::parse_double(f[static_cast<std::size_t>(col[1])], file, line_no, "x"));
    y.push_back(core::parse_double(f[static_cast<std::size_t>(col[2])], file, line_no, "y"));
    z.push_back(col[3] >= 0 ? core::parse_double(f[static_cast<std::size_t>(col[3])], file, line_no, "z") : 0.0);
    if (t.size() > 1 && !(t.back() > t[t.size() - 2]))
      throw core::InputError(file, line_no, "time", "not strictly increasing");
    if (col[4] >= 0) {
      const auto a = activity_from_string(f[static_cast<std::size_t>(col[4])]);
      if (!a) throw core::InputError(file, line_no, "activity", "unknown activity \"" + f[static_cast<std::size_t>(col[4])] + "\"");
      act.push_back(*a);
    }
  }
  if (t.size() < 2) throw core::InputError(file, line_no, "", "needs at least 2 rows");
  Truth truth;
  const auto n = static_cast<Eigen::Index>(t.size());
  truth.time = Eigen::Map<Eigen::VectorXd>(t.data(), n);
  truth.position.resize(n, 3);
  truth.position.col(0) = Eigen::Map<Eigen::VectorXd>(x.data(), n);
  truth.position.col(1) = Eigen::Map<Eigen::VectorXd>(y.data(), n);
  truth.position.col(2) = Eigen::Map<Eigen::VectorXd>(z.data(), n);
  truth.activity = std::move(act);
  return truth;
}

void write_truth_csv(const std::filesystem::path& path, const Truth& truth) {
  truth.Validate("truth");
  const bool act = !truth.activity.empty();
  std::string s = act ? "time,x,y,z,activity\n" : "time,x,y,z\n";
  for (Eigen::Index i = 0; i < truth.time.size(); ++i) {
    s += fmt::format("{:.9g},{:.9g},{:.9g},{:.9g}", truth.time[i], truth.position(i, 0), truth.position(i, 1), truth.position(i, 2));
    if (act) s += std::string(",") + to_string(truth.activity[static_cast<std::size_t>(i)]);
    s += '\n';
  }
  core::write_file_atomic(path, s);
}

}  // namespace isense::pdr
