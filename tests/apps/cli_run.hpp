#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace lockstep::testing {

/// What a run of the `lockstep` command (LOCKSTEP_CLI) printed and its exit status.
struct CliRun {
  int status = -1;  ///< exit status, -1 when it did not exit normally
  std::string out;  ///< stdout and stderr, interleaved as printed
};

/// Runs `lockstep ARGS` through the shell (`args` is shell text) and waits for it.
inline CliRun runCli(const std::string& args) {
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

}  // namespace lockstep::testing
