#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace lockstep::apps {

/// What `lockstep check` found for one scenario file.
struct CheckOutcome {
  enum class Status { Passed, Failed, Skipped, BadInput };
  std::filesystem::path file;
  Status status = Status::Skipped;
  /// Failed: one line per expectation that did not hold ("cost: expected 8, got 7").
  std::vector<std::string> failures;
  /// BadInput: the diagnostic (FILE:LINE:COLUMN: error: ...); Skipped: why.
  std::string message;
  /// Records rewritten by --update.
  std::vector<std::filesystem::path> updated;
  double seconds = 0.0;  ///< wall time of the file's runs
};

/// Runs the scenario `file` as its `expect:` block says (the planner, then with `physics:` the
/// Box2D run in closed loop) and compares. Skipped when the file has no `expect:` block. With
/// `update`, golden records are rewritten instead of compared. Safe to call from several
/// threads at once for different files.
CheckOutcome checkScenario(const std::filesystem::path& file, bool update);

/// The outcomes as JUnit XML (one testsuite, one testcase per file, failures with expected and
/// got in their message), the form CI systems read.
std::string junitXml(std::span<const CheckOutcome> outcomes);

}  // namespace lockstep::apps
