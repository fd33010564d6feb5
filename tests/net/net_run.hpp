#pragma once

#include <sys/wait.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace lockstep::testing {

/// What one `lockstep` command printed, stdout and stderr apart, and its exit status.
struct NetRun {
  int status = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `lockstep ARGS` (a shell command line) with a time limit of `seconds`.
inline NetRun runLockstep(const std::string& args, int seconds = 120) {
  static std::atomic<int> count{0};  // tests run commands from several threads
  const auto dir = std::filesystem::temp_directory_path();
  const std::string tag =
      "lockstep-net-" + std::to_string(getpid()) + "-" + std::to_string(++count);
  const auto out = dir / (tag + ".out"), err = dir / (tag + ".err");
  const std::string cmd = "timeout " + std::to_string(seconds) + " " + LOCKSTEP_CLI + " " + args +
                          " > " + out.string() + " 2> " + err.string();
  NetRun r;
  const int st = std::system(cmd.c_str());
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

/// `json` without its "seconds" lines (wall times differ from run to run).
inline std::string withoutTimes(const std::string& json) {
  std::istringstream in(json);
  std::string line, out;
  while (std::getline(in, line))
    if (line.find("\"seconds\"") == std::string::npos) out += line + "\n";
  return out;
}

}  // namespace lockstep::testing
