#pragma once
// Shared CLI conventions, implemented once: --json, --seed, --threads, exit codes.
#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

namespace isense::cli {

inline constexpr unsigned long long kDefaultSeed = 20110701ULL;

struct Context {
  bool json = false;                    ///< --json: machine-readable output on stdout
  unsigned long long seed = kDefaultSeed;  ///< --seed: every randomized command is reproducible
  unsigned threads = 0;                 ///< --threads: 0 = all cores
  std::function<void()> action;         ///< set by the leaf subcommand that was parsed
};

/// Registers the leaf's action; it runs after parsing, outside CLI11.
void on_run(CLI::App* leaf, Context& ctx, std::function<void()> action);

/// Prints JSON (indented) to stdout.
void print_json(const nlohmann::json& j);

void register_map(CLI::App& root, Context& ctx);
void register_map_fit(CLI::App* map, Context& ctx);   ///< `map fit`, inside the map group
void register_map_tune(CLI::App* map, Context& ctx);  ///< `map tune`, inside the map group
void register_map_reproduce(CLI::App* map, Context& ctx);  ///< `map reproduce`
void register_har(CLI::App& root, Context& ctx);
void register_demo(CLI::App& root, Context& ctx);
void register_pdr(CLI::App& root, Context& ctx);
void register_report(CLI::App& root, Context& ctx);
void register_imu(CLI::App& root, Context& ctx);
void register_sonar(CLI::App& root, Context& ctx);

/// Usage error raised by a command after parsing (exit code 2).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace isense::cli
