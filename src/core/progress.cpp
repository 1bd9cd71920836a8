#include "isense/core/progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace isense::core {

Progress::Progress(std::string label, std::size_t total)
    : label_(std::move(label)), total_(total),
      enabled_(::isatty(STDERR_FILENO) == 1 && std::getenv("ISENSE_NO_PROGRESS") == nullptr),
      start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

Progress::~Progress() {
  if (!enabled_) return;
  draw(done_.load());
  std::fputc('\n', stderr);
}

void Progress::advance(std::size_t k) {
  const std::size_t done = done_.fetch_add(k) + k;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  draw(done);
}

void Progress::draw(std::size_t done) {
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double pct = total_ ? 100.0 * static_cast<double>(done) / static_cast<double>(total_) : 100.0;
  std::fprintf(stderr, "\r%s: %zu/%zu (%.0f%%) %.1fs", label_.c_str(), done, total_, pct, secs);
  std::fflush(stderr);
}

}  // namespace isense::core
