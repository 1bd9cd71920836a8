// `isense har ...`: activity recognition (thesis Ch. 4).
#include "cli_common.hpp"

namespace isense::cli {

void register_har(CLI::App& root, Context& ctx) {
  auto* har = root.add_subcommand("har", "Human activity recognition on body-worn IMU data (thesis Ch. 4)");
  (void)har;
  (void)ctx;
}

}  // namespace isense::cli
