#include "isense/har/dataset.hpp"

#include "isense/core/data_dir.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <system_error>

#include "har/archive_reader.hpp"
#include "har/member_layout.hpp"
#include "har/segment_parser.hpp"
#include "isense/core/error.hpp"
#include "isense/core/parallel.hpp"

namespace isense::har {

const std::array<const char*, kNumActivities> kActivityNames = {
    "sitting", "standing", "lying on back", "lying on right side", "ascending stairs",
    "descending stairs", "standing in elevator", "moving in elevator",
    "walking in parking lot", "walking on treadmill flat", "walking on treadmill inclined",
    "running on treadmill", "stepper", "cross trainer", "cycling horizontal",
    "cycling vertical", "rowing", "jumping", "basketball"};

std::string channel_name(int c) {
  if (c < 0 || c >= kNumChannels) throw core::OptionError("channel", "must be in [0, 45)");
  return std::string(kUnitNames[static_cast<std::size_t>(c / 9)]) + "." +
         kAxisNames[static_cast<std::size_t>(c % 9)];
}

namespace {

namespace fs = std::filesystem;
using detail::SegmentKey;

struct Loaded {
  SegmentKey key;
  Segment signal;
  std::string source;
};

/// Which activities and subjects to keep, and what was found before filtering.
struct Selection {
  std::vector<int> activities, subjects;  // requested (0-based), empty = all
  bool keep(const SegmentKey& k) const {
    auto has = [](const std::vector<int>& v, int x) { return v.empty() || std::find(v.begin(), v.end(), x) != v.end(); };
    return has(activities, k.activity) && has(subjects, k.subject);
  }
};

Selection make_selection(const LoadOptions& options) {
  auto check = [](const std::vector<int>& v, int n, const char* field) {
    for (int x : v)
      if (x < 0 || x >= n)
        throw core::OptionError(field, "each entry must be in [0, " + std::to_string(n) +
                                           "), got " + std::to_string(x));
  };
  check(options.activities, kNumActivities, "LoadOptions.activities");
  check(options.subjects, kNumSubjects, "LoadOptions.subjects");
  return Selection{options.activities, options.subjects};
}

std::string read_file_bytes(const fs::path& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw core::InputError(path.string(), 0, "", std::string("cannot open: ") + std::strerror(errno));
  std::string bytes;
  char chunk[64 * 1024];
  std::size_t n = 0;
  while ((n = std::fread(chunk, 1, sizeof chunk, f.get())) > 0) bytes.append(chunk, n);
  if (std::ferror(f.get())) throw core::InputError(path.string(), 0, "", "read error");
  return bytes;
}

/// Reads one archive; `only_subject` >= 0 demands that every data member belongs to it.
std::vector<Loaded> load_archive(const fs::path& path, const Selection& sel, int only_subject,
                                 std::set<SegmentKey>* found) {
  std::vector<Loaded> out;
  SegmentKey current;
  const std::string prefix = path.string() + "!";
  auto want = [&](std::string_view name) {
    const std::string display = prefix + std::string(name);
    const std::optional<SegmentKey> key = detail::classify_member(name, display);
    if (!key) return false;
    if (only_subject >= 0 && key->subject != only_subject)
      throw core::InputError(display, 0, "", "member of subject p" + std::to_string(key->subject + 1) +
                                                 " inside the archive of subject p" +
                                                 std::to_string(only_subject + 1));
    found->insert(*key);
    current = *key;
    return sel.keep(*key);
  };
  auto take = [&](std::string_view name, std::string_view bytes) {
    std::string display = prefix + std::string(name);
    Segment s = detail::parse_segment(bytes, display, true);
    out.push_back(Loaded{current, std::move(s), std::move(display)});
  };
  detail::for_each_archive_member(path, want, take);
  return out;
}

/// aNN/pK/sMM.txt files below `root` (optionally under root/data).
std::vector<Loaded> load_directory(const fs::path& root, const Selection& sel,
                                   std::set<SegmentKey>* found) {
  std::vector<std::pair<SegmentKey, fs::path>> files;
  const auto opts = fs::directory_options::follow_directory_symlink | fs::directory_options::skip_permission_denied;
  for (auto it = fs::recursive_directory_iterator(root, opts); it != fs::recursive_directory_iterator(); ++it) {
    const std::string leaf = it->path().filename().string();
    if (it->is_directory()) {
      if (!leaf.empty() && leaf.front() == '.') it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file()) continue;
    const std::string rel = it->path().lexically_relative(root).generic_string();
    const std::optional<SegmentKey> key = detail::classify_member(rel, it->path().string());
    if (!key) continue;
    found->insert(*key);
    if (sel.keep(*key)) files.emplace_back(*key, it->path());
  }
  std::vector<Loaded> out(files.size());
  core::parallel_for(files.size(), [&](std::size_t i) {
    const std::string name = files[i].second.string();
    out[i] = Loaded{files[i].first, detail::parse_segment(read_file_bytes(files[i].second), name, true), name};
  });
  return out;
}

/// The archives pK.tar.xz (or .tar / .zip) of the selected subjects, read in parallel.
std::vector<Loaded> load_subject_archives(const fs::path& dir, const std::map<int, fs::path>& archives,
                                          const Selection& sel, std::set<SegmentKey>* found) {
  std::vector<std::pair<int, fs::path>> todo;
  if (sel.subjects.empty()) {
    todo.assign(archives.begin(), archives.end());
  } else {
    for (int k : std::set<int>(sel.subjects.begin(), sel.subjects.end())) {
      const auto it = archives.find(k);
      if (it == archives.end())
        throw core::InputError((dir / ("p" + std::to_string(k + 1) + ".tar.xz")).string(), 0, "",
                               "archive of subject p" + std::to_string(k + 1) + " not found");
      todo.emplace_back(*it);
    }
  }
  std::vector<std::vector<Loaded>> parts(todo.size());
  std::vector<std::set<SegmentKey>> keys(todo.size());
  core::parallel_for(todo.size(), [&](std::size_t i) {
    parts[i] = load_archive(todo[i].second, sel, todo[i].first, &keys[i]);
  });
  std::vector<Loaded> out;
  for (std::size_t i = 0; i < todo.size(); ++i) {
    found->insert(keys[i].begin(), keys[i].end());
    for (Loaded& l : parts[i]) out.push_back(std::move(l));
  }
  return out;
}

/// Per-subject archives in `dir` when it holds no aNN folders (the ../shared layout).
/// For each subject the first of pK.tar.xz, pK.tar, pK.zip that exists.
std::map<int, fs::path> subject_archives(const fs::path& dir) {
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string leaf = e.path().filename().string();
    const bool activity_folder = leaf.size() == 3 && leaf[0] == 'a' &&
                                 std::isdigit(static_cast<unsigned char>(leaf[1])) &&
                                 std::isdigit(static_cast<unsigned char>(leaf[2]));
    if (e.is_directory() && (leaf == "data" || activity_folder)) return {};
  }
  std::map<int, fs::path> archives;
  for (int k = 0; k < kNumSubjects; ++k)
    for (const char* ext : {".tar.xz", ".tar", ".zip"}) {
      const fs::path candidate = dir / ("p" + std::to_string(k + 1) + ext);
      std::error_code ec;
      if (fs::is_regular_file(candidate, ec)) {
        archives[k] = candidate;
        break;
      }
    }
  return archives;
}

/// Name of a segment that should exist, in the naming of a sibling that does.
std::string expected_name(const std::vector<Loaded>& all, const SegmentKey& missing) {
  for (const Loaded& l : all)
    if (l.key.subject == missing.subject) {
      const std::size_t stem = l.source.size() - detail::member_name(l.key).size();
      return l.source.substr(0, stem) + detail::member_name(missing);
    }
  return detail::member_name(missing);
}

void check_requested(const std::set<SegmentKey>& found, const Selection& sel, const fs::path& path) {
  if (found.empty())
    throw core::InputError(path.string(), 0, "",
                           "no aNN/pK/sMM.txt data found: not the Daily and Sports Activities layout");
  std::set<int> acts, subs;
  for (const SegmentKey& k : found) {
    acts.insert(k.activity);
    subs.insert(k.subject);
  }
  for (int a : sel.activities)
    if (!acts.count(a))
      throw core::InputError(path.string(), 0, "", "requested activity A" + std::to_string(a + 1) + " not present");
  for (int s : sel.subjects)
    if (!subs.count(s))
      throw core::InputError(path.string(), 0, "", "requested subject p" + std::to_string(s + 1) + " not present");
}

/// Sorts, rejects duplicates and demands the complete activity × subject × segment grid.
Dataset assemble(std::vector<Loaded> all) {
  std::sort(all.begin(), all.end(), [](const Loaded& a, const Loaded& b) { return a.key < b.key; });
  std::set<int> acts, subs, segs;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (i > 0 && all[i].key == all[i - 1].key)
      throw core::InputError(all[i].source, 0, "", "duplicate segment (also in " + all[i - 1].source + ")");
    acts.insert(all[i].key.activity);
    subs.insert(all[i].key.subject);
    segs.insert(all[i].key.segment);
  }
  std::size_t i = 0;
  for (int a : acts)
    for (int p : subs)
      for (int s : segs) {
        const SegmentKey want{a, p, s};
        if (i < all.size() && all[i].key == want) {
          ++i;
          continue;
        }
        throw core::InputError(expected_name(all, want), 0, "",
                               "missing segment: the data must form a complete activity x subject x "
                               "segment grid (" + std::to_string(acts.size()) + " x " +
                               std::to_string(subs.size()) + " x " + std::to_string(segs.size()) + ")");
      }
  Dataset d;
  d.signals.reserve(all.size());
  for (Loaded& l : all) {
    d.signals.push_back(std::move(l.signal));
    d.activity.push_back(l.key.activity);
    d.subject.push_back(l.key.subject);
    d.segment.push_back(l.key.segment);
    d.source.push_back(std::move(l.source));
  }
  return d;
}

}  // namespace

Dataset load_dataset(const std::filesystem::path& path, const LoadOptions& options) {
  const Selection sel = make_selection(options);
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw core::InputError(path.string(), 0, "", "no such file or directory");
  std::set<SegmentKey> found;
  std::vector<Loaded> all;
  if (fs::is_directory(st)) {
    const std::map<int, fs::path> archives = subject_archives(path);
    all = archives.empty() ? load_directory(path, sel, &found)
                           : load_subject_archives(path, archives, sel, &found);
  } else {
    all = load_archive(path, sel, -1, &found);
  }
  check_requested(found, sel, path);
  return assemble(std::move(all));
}

Segment read_segment_file(const std::filesystem::path& path, bool require_125_rows) {
  return detail::parse_segment(read_file_bytes(path), path.string(), require_125_rows);
}

std::filesystem::path embedded_data_path() {
  return core::embedded_data_dir() / "daily-sports-activities" / "dsa-subset.tar.xz";
}

std::filesystem::path full_data_path() {
  const char* env = std::getenv("ISENSE_DSA_DIR");
  if (env && !*env) return {};  // set but empty: explicitly "no full data"
  const fs::path dir = env ? fs::path(env) : fs::path(ISENSE_DEFAULT_DSA_DIR);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return {};
  const fs::path canonical = fs::weakly_canonical(dir, ec);
  return ec ? dir : canonical;
}

}  // namespace isense::har
