#include "apps/scenario_check.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <sstream>

#include "apps/planning.hpp"
#include "maps/scenario_expect.hpp"
#include "maps/scenario_loader.hpp"
#include "physics/controller.hpp"
#include "physics/record.hpp"

namespace lockstep::apps {
namespace {

using Status = CheckOutcome::Status;

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string yesNo(bool b) {
  return b ? "true" : "false";
}

// The smallest distance (metres) between the centres of two present robots over the samples
// of the run; infinity with fewer than two robots.
double minSeparation(const physics::SimulationResult& sim) {
  double best = std::numeric_limits<double>::infinity();
  for (const physics::Sample& s : sim.samples)
    for (std::size_t i = 0; i < s.robots.size(); ++i)
      for (std::size_t j = i + 1; j < s.robots.size(); ++j)
        if (s.present[i] && s.present[j])
          best = std::min(best, physics::distance(s.robots[i], s.robots[j]));
  return best;
}

// `label: expected N, got M` when `got` breaks `exact` / `max`.
void checkCost(const std::string& label, double got, const std::optional<double>& exact,
               const std::optional<double>& max, std::vector<std::string>& failures) {
  if (exact && got != *exact)
    failures.push_back(label + ": expected " + num(*exact) + ", got " + num(got));
  if (max && got > *max)
    failures.push_back(label + ": expected at most " + num(*max) + ", got " + num(got));
}

// A per-robot value of a plan (0 when the plan has none, e.g. the cycle cost of a finite run).
double robotValue(const std::vector<double>& values, std::size_t r) {
  return r < values.size() ? values[r] : 0.0;
}

void checkPlan(const maps::ScenarioExpect& e, const core::Problem& problem,
               const core::PlanResult& plan, std::vector<std::string>& failures) {
  if (e.satisfied && *e.satisfied != plan.satisfied)
    failures.push_back("satisfied: expected " + yesNo(*e.satisfied) + ", got " +
                       yesNo(plan.satisfied) +
                       (plan.reason.empty() ? "" : " (" + plan.reason + ")"));
  checkCost("cost", plan.cost, e.cost, e.costMax, failures);
  // A plan that is not a lasso is one with an empty cycle: cycle cost 0.
  checkCost("cycle_cost", plan.lasso ? plan.cycleCost : 0.0, e.cycleCost, e.cycleCostMax, failures);
  for (const maps::RobotExpect& re : e.robots) {
    std::size_t r = 0;
    while (r < problem.robots.size() && problem.robots[r].name != re.robot) ++r;
    checkCost("robots: " + re.robot + " cost", robotValue(plan.robotCost, r), re.cost, re.costMax,
              failures);
    checkCost("robots: " + re.robot + " cycle_cost", robotValue(plan.robotCycleCost, r),
              re.cycleCost, re.cycleCostMax, failures);
  }
}

// The golden record: compared with the run, or rewritten with `update`.
void checkRecord(const maps::PhysicsExpect& p, const core::Problem& problem,
                 const physics::SimulationResult& sim, bool update, CheckOutcome& out) {
  const std::string now = physics::recordRun(problem, sim);
  const std::string label = "physics record " + p.record.filename().string();
  if (update) {
    std::ofstream f(p.record, std::ios::binary);
    f << now;
    if (!f) throw maps::LoadError({p.record.string(), 1, 1, "cannot write the record"});
    out.updated.push_back(p.record);
    return;
  }
  std::ifstream in(p.record, std::ios::binary);
  if (!in) {
    out.failures.push_back(label + ": missing (write it with lockstep check --update)");
    return;
  }
  const std::string recorded((std::istreambuf_iterator<char>(in)), {});
  if (auto diff = physics::compareRuns(recorded, now, p.toleranceM))
    out.failures.push_back(label + ": the run differs (tolerance " + num(p.toleranceM) +
                           " m): " + *diff);
}

void checkPhysics(const maps::ScenarioExpect& e, const core::Problem& problem,
                  const Planner& planner, bool update, CheckOutcome& out) {
  const maps::PhysicsExpect& p = *e.physics;
  physics::SimulationDef def;
  if (p.maxTimeSeconds) def.maxTimeSeconds = *p.maxTimeSeconds;
  const PhysicalRun run =
      runPhysical(problem, planner, core::coord::defaultDecentralizedOptions(), def, false);
  const core::PlanResult physical = scorePhysical(problem, run);
  const physics::SimulationResult& sim = run.simulation;
  // The run is stopped at the first step past max_time.
  if (p.maxTimeSeconds && sim.simulatedSeconds > *p.maxTimeSeconds)
    out.failures.push_back("physics max_time: expected the run to end within " +
                           num(*p.maxTimeSeconds) + " s, it was stopped at " +
                           num(sim.simulatedSeconds) + " s");
  else if (e.satisfied.value_or(true) && !physical.satisfied)
    out.failures.push_back("physics: expected every spec satisfied, got: " + physical.reason);
  if (p.minSeparationM) {
    if (const double got = minSeparation(sim); got < *p.minSeparationM)
      out.failures.push_back("physics min_separation: expected at least " + num(*p.minSeparationM) +
                             " m, got " + num(got) + " m");
  }
  if (!p.record.empty()) checkRecord(p, problem, sim, update, out);
}

std::vector<std::string_view> plannerNameList() {
  std::vector<std::string_view> names;
  for (const Planner& p : planners()) names.push_back(p.name);
  return names;
}

void runChecks(const std::filesystem::path& file, bool update, CheckOutcome& out) {
  const std::optional<maps::ScenarioExpect> e = maps::loadExpect(file, plannerNameList());
  if (!e) {
    out.status = Status::Skipped;
    out.message = "no expect: block";
    return;
  }
  const Planner& planner = e->planner ? *findPlanner(*e->planner) : defaultPlanner();
  const core::Problem problem = loadForPlanner(file.string(), planner, false);
  if (const std::string why = plannerRefusal(problem, planner); !why.empty()) {
    out.status = Status::BadInput;
    out.message =
        file.string() + ":1:1: error: expect: planner " + std::string(planner.name) + ": " + why;
    return;
  }
  checkPlan(*e, problem, planner.run(problem, PlannerOptions{}), out.failures);
  if (e->physics) checkPhysics(*e, problem, planner, update, out);
  out.status = out.failures.empty() ? Status::Passed : Status::Failed;
}

std::string xmlEscaped(const std::string& s) {
  std::string r;
  for (const char c : s) {
    switch (c) {
      case '&':
        r += "&amp;";
        break;
      case '<':
        r += "&lt;";
        break;
      case '>':
        r += "&gt;";
        break;
      case '"':
        r += "&quot;";
        break;
      default:
        r += c;
    }
  }
  return r;
}

std::string joined(const std::vector<std::string>& lines, const char* sep) {
  std::string s;
  for (const std::string& l : lines) s += (s.empty() ? "" : sep) + l;
  return s;
}

}  // namespace

CheckOutcome checkScenario(const std::filesystem::path& file, bool update) {
  CheckOutcome out;
  out.file = file;
  const auto start = std::chrono::steady_clock::now();
  try {
    runChecks(file, update, out);
  } catch (const maps::LoadError& err) {
    out.status = Status::BadInput;
    out.message = err.diagnostic().str();
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

std::string junitXml(std::span<const CheckOutcome> outcomes) {
  std::size_t failed = 0, errors = 0, skipped = 0;
  double seconds = 0.0;
  for (const CheckOutcome& o : outcomes) {
    failed += o.status == Status::Failed;
    errors += o.status == Status::BadInput;
    skipped += o.status == Status::Skipped;
    seconds += o.seconds;
  }
  std::ostringstream x;
  const std::string counts = "tests=\"" + std::to_string(outcomes.size()) + "\" failures=\"" +
                             std::to_string(failed) + "\" errors=\"" + std::to_string(errors) +
                             "\" skipped=\"" + std::to_string(skipped) + "\"";
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites " << counts << ">\n"
    << "  <testsuite name=\"lockstep check\" " << counts << " time=\"" << seconds << "\">\n";
  for (const CheckOutcome& o : outcomes) {
    x << "    <testcase classname=\"lockstep.check\" name=\"" << xmlEscaped(o.file.string())
      << "\" time=\"" << o.seconds << "\"";
    if (o.status == Status::Passed) {
      x << "/>\n";
      continue;
    }
    x << ">\n";
    if (o.status == Status::Failed) {
      const std::string all = xmlEscaped(joined(o.failures, "; "));
      x << "      <failure message=\"" << all << "\">" << xmlEscaped(joined(o.failures, "\n"))
        << "</failure>\n";
    } else {
      const char* tag = o.status == Status::Skipped ? "skipped" : "error";
      x << "      <" << tag << " message=\"" << xmlEscaped(o.message) << "\"/>\n";
    }
    x << "    </testcase>\n";
  }
  x << "  </testsuite>\n</testsuites>\n";
  return x.str();
}

}  // namespace lockstep::apps
