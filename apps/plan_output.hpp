#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/model/plan_result.hpp"
#include "core/model/problem.hpp"

namespace lockstep::apps {

/// The contract's JSON object for a plan (scenario, planner, satisfied, cost, robots, events,
/// and `reason` when unsatisfied), plus a `stats` object.
/// `eventTimes`, when given, adds each event's time in seconds as `"t"` (for `simulate`).
/// `eventLaps`, when given (a lasso run of `simulate`), adds each event's lap as `"cycle"` (0
/// in the prefix, k in the k-th lap of the cycle) and `"cycles": cycles` (laps carried out).
std::string planJson(const core::Problem& p, const core::PlanResult& r,
                     const std::vector<double>* eventTimes = nullptr,
                     const std::vector<std::uint32_t>* eventLaps = nullptr, std::size_t cycles = 0);

/// The text line of a plan's certified lower bound: "lower bound 9  gap 1.111 (cost / lower
/// bound)", or without the gap when the plan is not satisfied; infinite bounds say so.
std::string boundLine(double cost, double lowerBound, bool satisfied);

/// A readable summary: a robot table and the event list.
std::string planText(const core::Problem& p, const core::PlanResult& r);

}  // namespace lockstep::apps
