#pragma once
/// |DFT| of the 45 channels of a segment (Eq. 4.1) with one FFTW plan. Private.
#include "isense/har/dataset.hpp"

namespace isense::har::detail {

inline constexpr int kSpectrumBins = kSamplesPerSegment / 2 + 1;  ///< bins 0..62 of r2c

/// Per-thread workspace: the FFTW-aligned input (kSamplesPerSegment × kNumChannels,
/// column-major: one channel after another) and the squared magnitudes
/// |S_DFT(k)|² for k = 0..62 of each channel (kSpectrumBins × kNumChannels).
/// The plan is created once per process (FFTW_ESTIMATE, so the same algorithm and the
/// same rounding on every run) under a mutex, since FFTW's planner is not thread-safe;
/// executing it from several threads on their own workspaces is safe.
class SpectrumWorkspace {
 public:
  SpectrumWorkspace();
  ~SpectrumWorkspace();
  SpectrumWorkspace(const SpectrumWorkspace&) = delete;
  SpectrumWorkspace& operator=(const SpectrumWorkspace&) = delete;

  double* input() { return in_; }
  /// Transforms input() and fills power(); input() is preserved.
  void compute();
  const double* power(int channel) const { return power_ + channel * kSpectrumBins; }

 private:
  double* in_ = nullptr;
  void* out_ = nullptr;  // fftw_complex[kSpectrumBins * kNumChannels]
  double* power_ = nullptr;
};

/// The calling thread's workspace (created on first use).
SpectrumWorkspace& thread_spectrum_workspace();

}  // namespace isense::har::detail
