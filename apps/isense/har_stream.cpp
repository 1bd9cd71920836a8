// `isense har predict --stream`: the read loop (stdin, file, `tail -f` follow) and the
// label output (plain text or JSON Lines).
#include "har_stream.hpp"

#include <fmt/format.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "isense/core/error.hpp"
#include "isense/har/dataset.hpp"
#include "isense/har/streaming.hpp"

namespace isense::cli {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kPollInterval = std::chrono::milliseconds(100);

void print_label(const har::StreamLabel& l, bool json, std::ostream& out) {
  const int activity = l.label >= 0 ? l.label + 1 : 0;
  if (json) {
    // ordered_json keeps the documented key order in every line.
    const nlohmann::ordered_json j = {
        {"time_s", l.time_s}, {"sample", l.sample_index}, {"activity", activity}, {"name", l.name}, {"score", l.score}};
    out << j.dump() << '\n';
  } else {
    out << fmt::format("{:6.2f} s  A{} {} (score {:.2f})\n", l.time_s, activity, l.name, l.score);
  }
  out.flush();  // a live consumer reads each label as it comes
}

}  // namespace

void run_har_stream(const har::TrainedModel& model, const std::string& in, bool follow, double idle_timeout_s,
                    bool json, std::ostream& out) {
  const bool from_stdin = in == "-";
  const std::string source = from_stdin ? "<stdin>" : in;
  har::StreamLineParser parser(source);
  har::StreamClassifier classifier(model);
  Eigen::RowVectorXd sample(har::kNumChannels);
  const auto consume = [&](const std::string& line) {
    if (!parser.parse(line, sample)) return;
    if (const auto label = classifier.push(sample)) print_label(*label, json, out);
  };

  std::string line;
  if (from_stdin) {
    while (std::getline(std::cin, line)) consume(line);
    if (std::cin.bad()) throw core::InputError(source, 0, "", "read error");
  } else {
    std::ifstream file(in, std::ios::binary);
    if (!file) throw core::InputError(source, 0, "", "cannot open the file");
    // `pending` holds a partially written last line until its '\n' arrives.
    std::string pending;
    auto last_data = Clock::now();
    const auto idle = std::chrono::duration<double>(idle_timeout_s);
    for (;;) {
      std::getline(file, line);
      if (file.bad()) throw core::InputError(source, parser.line() + 1, "", "read error");
      if (!file.eof()) {  // a complete line
        last_data = Clock::now();
        if (pending.empty()) {
          consume(line);
        } else {
          pending += line;
          consume(pending);
          pending.clear();
        }
        continue;
      }
      if (!line.empty()) {
        pending += line;
        last_data = Clock::now();
      }
      if (!follow) break;
      if (idle_timeout_s > 0 && Clock::now() - last_data >= idle) break;
      file.clear();  // drop EOF; the next read continues from the same position
      std::this_thread::sleep_for(kPollInterval);
    }
    // A final line without '\n': the writer is done (EOF, or idle for the timeout).
    if (!pending.empty()) consume(pending);
  }
  if (classifier.samples() < har::kSamplesPerSegment)
    throw core::InputError(source, 0, "", "fewer than 125 samples: no complete 5-s window");
}

}  // namespace isense::cli
