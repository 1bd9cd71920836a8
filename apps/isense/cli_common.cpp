#include "cli_common.hpp"

#include <iostream>

namespace isense::cli {

void on_run(CLI::App* leaf, Context& ctx, std::function<void()> action) {
  leaf->callback([&ctx, action = std::move(action)] { ctx.action = action; });
}

void print_json(const nlohmann::json& j) { std::cout << j.dump(2) << '\n'; }

}  // namespace isense::cli
