#pragma once
/// The DTW recursion and its lower bounds, shared by dtw_distance, DTW₁ and DTW₂'s search.
namespace isense::har::detail {

/// Band half-width actually used: window < 0 or ≥ n−1 means n−1 (no constraint).
inline int dtw_band(int n, int window) { return window < 0 || window >= n - 1 ? n - 1 : window; }

/// The DP with rows = a, columns = b, band |i − j| ≤ w (0 ≤ w ≤ n−1). Returns +∞ as soon
/// as min_j D(i, j) > abandon for a row i. `buf` holds 2(n + 1) doubles. Finite results
/// equal the naive recursion bit for bit.
double dtw_kernel(const double* a, const double* b, int n, int w, double abandon, double* buf);

/// Sequences per dtw_kernel_batch call.
inline constexpr int kDtwLanes = 16;

/// dtw_kernel of `a` against kDtwLanes sequences b[l] at once: out[l] = the distance, or +∞
/// once a row minimum of lane l exceeds abandon[l] (the batch stops when every lane has).
/// Each lane equals dtw_kernel bit for bit; uses AVX-512/AVX2 when the CPU has them.
void dtw_kernel_batch(const double* a, const double* const* b, int n, int w,
                      const double* abandon, double* out);
/// Test hook: dtw_kernel_batch with implementation 0 (baseline), 1 (AVX2) or 2 (AVX-512F);
/// false if this CPU lacks it.
bool dtw_kernel_batch_variant(int variant, const double* a, const double* const* b, int n,
                              int w, const double* abandon, double* out);

/// LB_Kim (first/last cells, plus the cheapest second/second-to-last step when n ≥ 4):
/// every warping path contains these cells.
double lb_kim(const double* a, const double* b, int n, int w);

/// Envelope of s over the band: upper[i] = max s[i−w..i+w], lower[i] = min (O(n)).
void dtw_envelope(const double* s, int n, int w, double* upper, double* lower);

/// LB_Keogh: Σ_i distance of q[i] to [lower[i], upper[i]], where the envelope is that of
/// the other sequence; every element of q is matched inside its band.
double lb_keogh(const double* q, const double* upper, const double* lower, int n);

}  // namespace isense::har::detail
