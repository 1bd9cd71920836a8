#pragma once
/// Ground-truth files: CSV "time,x,y,z,activity" (s, m, and standing / walking / turning /
/// stairs), as `isense pdr simulate` writes them.
#include <filesystem>

#include "isense/pdr/recording.hpp"

namespace isense::pdr {

/// core::InputError naming file, line and column: missing header columns, a non-numeric
/// value, an unknown activity, time not strictly increasing, fewer than 2 rows. The
/// activity column is optional.
Truth read_truth_csv(const std::filesystem::path& path);
/// Atomic write; activity written when truth.activity is non-empty.
void write_truth_csv(const std::filesystem::path& path, const Truth& truth);

}  // namespace isense::pdr
