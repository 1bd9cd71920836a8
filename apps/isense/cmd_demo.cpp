// `isense demo`: every capability on embedded defaults.
#include "cli_common.hpp"

namespace isense::cli {

void register_demo(CLI::App& root, Context& ctx) {
  auto* demo = root.add_subcommand("demo", "Run every capability on embedded defaults; outputs in --out");
  (void)demo;
  (void)ctx;
}

}  // namespace isense::cli
