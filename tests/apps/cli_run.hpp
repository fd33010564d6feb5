#pragma once

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <string>

#include "tests/support/paths.hpp"

namespace lockstep::testing {

/// What a run of the `lockstep` binary printed (stdout and stderr together) and its status.
struct CliRun {
  int status = -1;
  std::string out;
  /// The first line of `out`, without its newline.
  [[nodiscard]] std::string firstLine() const { return out.substr(0, out.find('\n')); }
};

/// Runs `lockstep ARGS` (a shell command line) and collects its output.
inline CliRun run(const std::string& args) {
  const std::string cmd = std::string(LOCKSTEP_CLI) + " " + args + " 2>&1";
  CliRun r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int st = pclose(pipe);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

/// The path of a scenario or map of the project's library.
inline std::string lib(const char* f) {
  return libraryFile(f).string();
}

}  // namespace lockstep::testing
