#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/model/plan_result.hpp"
#include "core/model/problem.hpp"
#include "tests/support/random_scenario.hpp"
#include "tests/support/reference_search.hpp"

namespace lockstep::testing {

/// Which invariants checkScenario tests.
struct CheckOptions {
  /// Compare the exact planner (A* and Dijkstra) with the reference search.
  bool reference = true;
  /// Also run the selfish and decentralized planners and check their runs.
  bool everyPlanner = false;
  std::size_t referenceStates = 200'000;  ///< ReferenceOptions::maxStates
  std::size_t exactStates = 400'000;      ///< SearchOptions::maxStates of the exact planner
  /// A search of a scenario's checks that takes longer is a finding (checkGenerated runs each
  /// scenario in a child; every search starts with this budget, the reference search gives up
  /// undecided at 90% of it).
  std::size_t secondsPerScenario = 60;
  /// Told the name of each search before it starts ("the reference search", "the exact
  /// planner (A*)", ...), when set: a scenario that takes too long is charged to the search
  /// that was running, and a slow reference search (the oracle) is not a planner's finding.
  std::function<void(const std::string&)> onStage;
};

/// What checkScenario found. Every entry of `findings` is one violated invariant.
struct CheckReport {
  std::vector<std::string> findings;
  bool referenceDecided = false;  ///< the reference search ended (optimal or infeasible)
  bool exactDecided = false;      ///< the exact planner ended (satisfied or infeasible)
  bool referenceSlow = false;     ///< the reference search ran out of time (checkGenerated)
};

/// Problems with a planner's result: an illegal replay, a cost that differs from the replay's,
/// a spec claimed to hold that does not, a failure without a reason. Empty when it is valid.
std::vector<std::string> runProblems(const core::Problem& problem, const core::PlanResult& r);

/// Runs the planners on `problem` and checks: the exact planner's cost and feasibility equal
/// the reference search's (when it ends), A* and Dijkstra agree, every result replays validly,
/// no satisfied run costs less than the optimum, the decentralized planner succeeds or says why.
/// Scenarios with disturbances go to the decentralized planner only.
CheckReport checkScenario(const core::Problem& problem, const CheckOptions& options);

/// Counters of a campaign.
struct CampaignStats {
  std::size_t scenarios = 0;  ///< scenarios generated and checked
  std::size_t referenceDecided = 0;
  std::size_t exactDecided = 0;
  std::size_t invalid = 0;  ///< generated scenarios the loader rejected (each a finding)
  /// Scenarios the reference search could not decide within CheckOptions::secondsPerScenario
  /// (the oracle was too slow: not a finding, the planners were not judged).
  std::size_t referenceSlow = 0;
  std::size_t findings = 0;
};

/// One finding of a campaign: the scenario (shrunk while it still fails) and what failed.
struct Finding {
  std::uint64_t seed = 0;  ///< the campaign seed of the scenario
  std::string yaml;        ///< the shrunk scenario
  std::string original;    ///< the scenario as generated
  std::vector<std::string> problems;
};

/// Checks one generated scenario in a child process (a crash or a hang is a finding too); on a
/// failure, shrinks it and reports it to `onFinding`. Returns whether the scenario passed.
/// `seed` only labels the finding.
bool checkGenerated(const RandomScenario& s, const CheckOptions& options,
                    const std::filesystem::path& libraryDir, std::uint64_t seed,
                    CampaignStats& stats, const std::function<void(const Finding&)>& onFinding);

/// Scenario `index` of the campaign with seed `seed` (independent of the other scenarios).
std::uint64_t scenarioSeed(std::uint64_t seed, std::size_t index);

/// The library folder of the source tree this was built from.
std::filesystem::path campaignLibraryDir();

/// Text of a finding for logs: seed, problems, the shrunk scenario.
std::string describe(const Finding& f);

}  // namespace lockstep::testing
