#pragma once

namespace lockstep::apps {

/// The exit status of every `lockstep` command.
enum class ExitCode : int {
  Success = 0,   ///< every spec satisfied (or help printed, a file written, runs matching)
  Failure = 1,   ///< no satisfying run, a physical run that stopped, runs that differ
  BadInput = 2,  ///< bad arguments, an unreadable or invalid file, an output that cannot be written
};

/// `code` as the process exit status.
constexpr int exitStatus(ExitCode code) {
  return static_cast<int>(code);
}

/// Success when `ok`, else Failure.
constexpr ExitCode successIf(bool ok) {
  return ok ? ExitCode::Success : ExitCode::Failure;
}

}  // namespace lockstep::apps
