#pragma once
/// Progress of long loops on stderr, shown only when stderr is a terminal.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace isense::core {

/// Thread-safe: advance() may be called from parallel_for workers.
class Progress {
 public:
  Progress(std::string label, std::size_t total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  void advance(std::size_t k = 1);
  /// Whether anything is drawn (stderr is a terminal and ISENSE_NO_PROGRESS is unset).
  bool enabled() const noexcept { return enabled_; }

 private:
  void draw(std::size_t done);
  std::string label_;
  std::size_t total_;
  std::atomic<std::size_t> done_{0};
  bool enabled_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace isense::core
