#pragma once
// `isense har predict --stream`: classifies a live 45-column IMU stream with a sliding
// 5-s window, one label per second.
#include <ostream>
#include <string>

#include "isense/har/model_file.hpp"

namespace isense::cli {

/// Reads samples from `in` ("-" = stdin, read until EOF; else a file path) and writes one
/// label per completed window to `out`, flushed at once: plain text
/// "  5.00 s  A9 <name> (score 0.93)" or, with `json`, one JSON object per line
/// {"time_s","sample","activity","name","score"} (activity = label + 1, 0 = unclassified).
/// With `follow` a file is read like `tail -f`: at EOF it polls every 100 ms, consuming
/// only complete lines, and stops after `idle_timeout_s` seconds without new data
/// (<= 0 = never); a final line without '\n' is parsed when reading stops. Throws
/// core::InputError for an unreadable file, a malformed line (naming its line and
/// column), or fewer than 125 samples in total.
void run_har_stream(const har::TrainedModel& model, const std::string& in, bool follow, double idle_timeout_s,
                    bool json, std::ostream& out);

}  // namespace isense::cli
