#pragma once
// Runs the isense binary with arguments; captures exit code, stdout and stderr.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace isense::testing {

struct Outcome {
  int code = -1;
  std::string out, err;
};

/// stderr goes through a temporary file in `scratch` (created if missing).
inline Outcome run_cli(const std::string& args, const std::filesystem::path& scratch) {
  static int counter = 0;
  std::filesystem::create_directories(scratch);
  const auto err_file = scratch / ("stderr_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  const std::string cmd = std::string(ISENSE_CLI) + " " + args + " 2>" + err_file.string();
  Outcome r;
  FILE* p = ::popen(cmd.c_str(), "r");
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_file);
  r.err.assign(std::istreambuf_iterator<char>(in), {});
  std::filesystem::remove(err_file);
  return r;
}

}  // namespace isense::testing
