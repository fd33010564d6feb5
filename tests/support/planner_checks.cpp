#include "tests/support/planner_checks.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <optional>
#include <sstream>
#include <string_view>

#include "core/baseline/centralized.hpp"
#include "core/coord/decentralized.hpp"
#include "maps/diagnostic.hpp"
#include "tests/support/replay_checker.hpp"

namespace lockstep::testing {
namespace {

constexpr double kEps = 1e-9;
constexpr const char* kReferenceStage = "the reference search";
constexpr const char* kExactStage = "the exact planner (A*)";
// A line of the child's report that names the search starting now.
constexpr std::string_view kStageMark = "@stage ";

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The exact planner gave up (state limit, packed state too small) rather than decided.
bool undecided(const core::PlanResult& r) {
  if (r.satisfied) return false;
  for (const char* mark : {"(--max-states)", "beyond the packed state", "more than the exact"})
    if (r.reason.find(mark) != std::string::npos) return true;
  return false;
}

}  // namespace

std::vector<std::string> runProblems(const core::Problem& p, const core::PlanResult& r) {
  std::vector<std::string> out;
  const std::string who = r.planner + ": ";
  const ReplayVerdict v = checkReplay(p, toNamed(p, r.events));
  if (!v.legal) return {who + "illegal run: " + v.error};
  if (std::abs(v.cost - r.cost) > kEps)
    out.push_back(who + "claims cost " + num(r.cost) + ", the replay costs " + num(v.cost));
  for (std::size_t i = 0; i < p.robots.size(); ++i) {
    if (i < r.robotCost.size() && std::abs(v.robotCost[i] - r.robotCost[i]) > kEps)
      out.push_back(who + p.robots[i].name + " claims cost " + num(r.robotCost[i]) +
                    ", the replay costs " + num(v.robotCost[i]));
    if (i < r.robotSatisfied.size() && r.robotSatisfied[i] && !v.satisfied[i])
      out.push_back(who + "claims the spec of " + p.robots[i].name +
                    " holds, the replay says it does not");
  }
  if (r.satisfied && !v.allSatisfied())
    out.push_back(who + "claims every spec holds, the replay says not");
  if (!r.satisfied && r.reason.empty()) out.push_back(who + "fails without a reason");
  return out;
}

CheckReport checkScenario(const core::Problem& p, const CheckOptions& o) {
  CheckReport rep;
  auto add = [&](std::vector<std::string> v) {
    rep.findings.insert(rep.findings.end(), v.begin(), v.end());
  };
  const bool disturbed = !p.disturbances.empty();
  core::search::SearchOptions astar;
  astar.maxStates = o.exactStates;
  std::vector<core::PlanResult> exact;  // A*, then Dijkstra when compared with the reference
  auto stage = [&](const char* name) {
    if (o.onStage) o.onStage(name);
  };
  if (!disturbed) {
    stage(kExactStage);
    exact.push_back(core::baseline::planCentralized(p, astar));
    add(runProblems(p, exact[0]));
    rep.exactDecided = !undecided(exact[0]);
  }
  ReferenceResult ref;
  if (!disturbed && o.reference) {
    stage(kReferenceStage);
    // The oracle gives up before its time is up (each search has CheckOptions's budget).
    ReferenceOptions ro{o.referenceStates};
    ro.deadline = std::chrono::steady_clock::now() +
                  std::chrono::milliseconds(900 * static_cast<long long>(o.secondsPerScenario));
    ref = referenceOptimum(p, ro);
    if (ref.status == ReferenceStatus::Inconsistent)
      add({"reference search: its own run fails the replay: " + ref.detail});
    rep.referenceDecided =
        ref.status == ReferenceStatus::Optimal || ref.status == ReferenceStatus::Infeasible;
    core::search::SearchOptions dijkstra = astar;
    dijkstra.useHeuristic = false;
    stage("the exact planner (Dijkstra)");
    exact.push_back(core::baseline::planCentralized(p, dijkstra));
    add(runProblems(p, exact[1]));
    for (std::size_t k = 0; k < exact.size() && rep.referenceDecided; ++k) {
      const core::PlanResult& e = exact[k];
      const std::string mode = k == 0 ? "centralized (A*)" : "centralized (Dijkstra)";
      if (undecided(e)) continue;
      const bool feasible = ref.status == ReferenceStatus::Optimal;
      if (e.satisfied != feasible)
        add({mode + (e.satisfied ? " finds a run, the reference says none exists"
                                 : " finds no run (" + e.reason + "), the reference finds cost " +
                                       num(ref.cost))});
      else if (feasible && std::abs(e.cost - ref.cost) > kEps)
        add({mode + " cost " + num(e.cost) + ", the reference optimum is " + num(ref.cost)});
    }
  }
  if (!o.everyPlanner && !disturbed) return rep;

  // The best known optimum: the reference's when it decided, else the exact planner's.
  bool known = false, feasible = false;
  double optimum = 0.0;
  std::string source = "the reference search's";
  if (rep.referenceDecided) {
    known = true;
    feasible = ref.status == ReferenceStatus::Optimal;
    optimum = ref.cost;
  } else if (!exact.empty() && rep.exactDecided) {
    source = "the exact planner's";
    known = true;
    feasible = exact[0].satisfied;
    optimum = exact[0].cost;
  }
  std::vector<core::PlanResult> others;
  if (!disturbed) {
    stage("the selfish planner");
    others.push_back(core::baseline::planSelfish(p, astar));
  }
  stage("the decentralized planner");
  others.push_back(core::coord::planDecentralized(p));
  for (const core::PlanResult& r : others) {
    const std::vector<std::string> bad = runProblems(p, r);
    add(bad);
    if (!bad.empty() || !r.satisfied || !known || disturbed) continue;
    if (!feasible)
      add({r.planner + " satisfies every spec, " + source + " optimum says no run exists"});
    else if (r.cost < optimum - kEps)
      add({r.planner + " costs " + num(r.cost) + ", below " + source + " optimum " + num(optimum)});
  }
  return rep;
}

std::uint64_t scenarioSeed(std::uint64_t seed, std::size_t index) {
  SeededChoices c(seed * 0x100000001b3ull + index);
  return (static_cast<std::uint64_t>(c.below(1u << 31)) << 32) ^ c.below(1u << 31) ^ index;
}

std::filesystem::path campaignLibraryDir() {
  return std::filesystem::path(LOCKSTEP_SOURCE_DIR) / "maps" / "library";
}

namespace {

// Problems of a scenario as text: the loader's rejection or the failed checks.
std::vector<std::string> problemsOf(const RandomScenario& s, const CheckOptions& o,
                                    const std::filesystem::path& dir, CheckReport& report) {
  std::optional<core::Problem> p;
  try {
    p.emplace(loadRandomScenario(s.yaml(), dir));
  } catch (const maps::LoadError& e) {
    return {std::string("the loader rejects a valid scenario: ") + e.what()};
  }
  report = checkScenario(*p, o);
  return report.findings;
}

// problemsOf in a child process, so that a planner that crashes or hangs becomes a finding
// instead of ending the campaign. The child sends "R E" (decided flags), then one problem a line.
std::vector<std::string> isolatedProblemsOf(const RandomScenario& s, const CheckOptions& o,
                                            const std::filesystem::path& dir, CheckReport& report) {
  int fds[2];
  if (::pipe(fds) != 0) return problemsOf(s, o, dir, report);
  std::fflush(nullptr);
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return problemsOf(s, o, dir, report);
  }
  if (child == 0) {
    ::close(fds[0]);
    ::alarm(static_cast<unsigned>(o.secondsPerScenario));
    CheckOptions staged = o;
    // Each search gets the whole budget: "no answer" names the one that took it all.
    staged.onStage = [fd = fds[1], budget = o.secondsPerScenario](const std::string& name) {
      const std::string line = std::string(kStageMark) + name + "\n";
      [[maybe_unused]] const ssize_t k = ::write(fd, line.data(), line.size());
      ::alarm(static_cast<unsigned>(budget));
    };
    CheckReport r;
    std::string out;
    for (std::string line : problemsOf(s, staged, dir, r)) {
      std::replace(line.begin(), line.end(), '\n', ' ');
      out += line + "\n";
    }
    out = std::to_string(r.referenceDecided) + " " + std::to_string(r.exactDecided) + "\n" + out;
    for (std::size_t done = 0; done < out.size();) {
      const ssize_t k = ::write(fds[1], out.data() + done, out.size() - done);
      if (k <= 0) break;
      done += static_cast<std::size_t>(k);
    }
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string text;
  char buf[4096];
  for (ssize_t k; (k = ::read(fds[0], buf, sizeof buf)) > 0;)
    text.append(buf, static_cast<std::size_t>(k));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  std::istringstream in(text);
  std::string line, running = "the loader";
  while (in.peek() == '@' && std::getline(in, line)) running = line.substr(kStageMark.size());
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    if (sig == SIGALRM && running == kReferenceStage) {
      report.referenceSlow = true;  // the oracle, not a planner, ran out of time
      return {};
    }
    return {(sig == SIGALRM ? "no answer within " + std::to_string(o.secondsPerScenario) + " s"
                            : std::string("crash: ") + ::strsignal(sig)) +
            " (in " + running + ")"};
  }
  std::vector<std::string> problems;
  if (std::getline(in, line)) {
    report.referenceDecided = line.size() >= 1 && line[0] == '1';
    report.exactDecided = line.size() >= 3 && line[2] == '1';
  }
  while (std::getline(in, line)) problems.push_back(line);
  return problems;
}

}  // namespace

bool checkGenerated(const RandomScenario& s, const CheckOptions& o,
                    const std::filesystem::path& dir, std::uint64_t seed, CampaignStats& stats,
                    const std::function<void(const Finding&)>& onFinding) {
  ++stats.scenarios;
  CheckReport report;
  Finding f;
  f.problems = isolatedProblemsOf(s, o, dir, report);
  stats.referenceDecided += report.referenceDecided;
  stats.exactDecided += report.exactDecided;
  stats.referenceSlow += report.referenceSlow;
  if (f.problems.empty()) return true;
  const bool loader = f.problems[0].starts_with("the loader");
  stats.invalid += loader;
  ++stats.findings;
  // Shrink: take any one-step-smaller scenario that still fails, until none does. Smaller
  // variants of a scenario the loader rejects may be invalid themselves: those stay as they are.
  RandomScenario small = s;
  for (bool shrunk = !loader; shrunk;) {
    shrunk = false;
    for (const RandomScenario& t : shrinkCandidates(small)) {
      CheckReport ignored;
      std::vector<std::string> still = isolatedProblemsOf(t, o, dir, ignored);
      if (still.empty() || still[0].starts_with("the loader")) continue;
      small = t;
      f.problems = std::move(still);
      shrunk = true;
      break;
    }
  }
  f.seed = seed;
  f.yaml = small.yaml();
  f.original = s.yaml();
  onFinding(f);
  return false;
}

std::string describe(const Finding& f) {
  std::string out = "finding (scenario seed " + std::to_string(f.seed) + "):\n";
  for (const auto& p : f.problems) out += "  - " + p + "\n";
  out += "shrunk scenario:\n" + f.yaml;
  if (f.original != f.yaml) out += "as generated:\n" + f.original;
  return out;
}

}  // namespace lockstep::testing
