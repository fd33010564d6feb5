#include "apps/plan_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/io/json_writer.hpp"

namespace lockstep::apps {

using core::actionName;
using core::JsonWriter;

namespace {

// Why robot `i`'s spec does not hold: its own reason (a robot left out), else the run's.
std::string robotReason(const core::PlanResult& r, std::size_t i) {
  if (i < r.robotReason.size() && !r.robotReason[i].empty()) return r.robotReason[i];
  return r.satisfied ? std::string() : r.reason;
}

// Which robots' batches of deliveries were ordered instead of searched (empty when none).
std::string planOrderNote(const core::Problem& p, const core::PlanResult& r) {
  std::string heuristic, subsets;
  for (std::size_t i = 0; i < r.robotPlanOrder.size(); ++i) {
    std::string& list = r.robotPlanOrder[i] == "heuristic" ? heuristic : subsets;
    if (r.robotPlanOrder[i].empty()) continue;
    list += (list.empty() ? "" : ", ") + p.robots[i].name;
  }
  std::string out;
  if (!heuristic.empty())
    out += "note: too many deliveries to search the plans of " + heuristic +
           ": their deliveries were ordered by a heuristic (cheapest insertion, 2-opt, or-opt), "
           "not proven cheapest\n";
  if (!subsets.empty())
    out += "note: the deliveries of " + subsets +
           " were ordered by dynamic programming over subsets instead of a search (as cheap)\n";
  return out;
}

void writeEvents(JsonWriter& w, const core::Problem& p, const std::vector<core::Event>& events,
                 const std::vector<double>* eventTimes,
                 const std::vector<std::uint32_t>* eventLaps = nullptr) {
  w.beginArray();
  for (std::size_t k = 0; k < events.size(); ++k) {
    const core::Event& e = events[k];
    w.beginObject();
    w.key("robot").value(p.robot(e.robot).name);
    w.key("action").value(actionName(e.kind));
    if (e.kind == core::ActionKind::Move) {
      w.key("from").value(p.workspace.regionName(e.from));
      w.key("to").value(p.workspace.regionName(e.to));
    } else {
      w.key("object").value(p.object(e.object).name);
      w.key("region").value(p.workspace.regionName(e.from));
    }
    w.key("step").value(k + 1);
    if (eventTimes && k < eventTimes->size()) w.key("t").value((*eventTimes)[k]);
    if (eventLaps && k < eventLaps->size()) w.key("cycle").value(std::size_t{(*eventLaps)[k]});
    w.endObject();
  }
  w.endArray();
}

}  // namespace

std::string planJson(const core::Problem& p, const core::PlanResult& r,
                     const std::vector<double>* eventTimes,
                     const std::vector<std::uint32_t>* eventLaps, std::size_t cycles) {
  JsonWriter w;
  w.beginObject();
  w.key("scenario").value(p.name);
  w.key("planner").value(r.planner);
  w.key("satisfied").value(r.satisfied);
  w.key("cost").value(r.cost);
  if (r.lowerBound) w.key("lower_bound").value(*r.lowerBound);
  if (r.lasso) w.key("cycle_cost").value(r.cycleCost);  // extension: lasso plans
  if (eventLaps) w.key("cycles").value(cycles);         // extension: a lasso run's laps
  if (!r.satisfied) w.key("reason").value(r.reason);
  w.key("robots").beginArray();
  for (std::size_t i = 0; i < p.robots.size(); ++i) {
    w.beginObject();
    w.key("name").value(p.robots[i].name);
    w.key("cost").value(i < r.robotCost.size() ? r.robotCost[i] : 0.0);
    if (r.lasso) w.key("cycle_cost").value(i < r.robotCycleCost.size() ? r.robotCycleCost[i] : 0.0);
    const bool satisfied = i < r.robotSatisfied.size() && r.robotSatisfied[i];
    w.key("satisfied").value(satisfied);
    if (const std::string why = robotReason(r, i); !satisfied && !why.empty())
      w.key("reason").value(why);
    if (i < r.robotPresent.size() && !r.robotPresent[i]) w.key("present").value(false);
    w.key("start").value(p.workspace.regionName(p.robots[i].start));
    w.key("spec").value(p.robots[i].specText);
    if (i < r.robotPlanOrder.size() && !r.robotPlanOrder[i].empty())
      w.key("plan_order").value(r.robotPlanOrder[i]);
    w.endObject();
  }
  w.endArray();
  w.key("events");
  writeEvents(w, p, r.events, eventTimes, eventLaps);
  if (r.lasso) {
    // Extension: the events repeated forever after `events` (docs/scenario-format.md).
    w.key("cycle");
    writeEvents(w, p, r.cycle, nullptr);
  }
  if (!r.noticed.empty()) {
    // Extension: what a physical run noticed by itself (docs/scenario-format.md, faults).
    w.key("noticed").beginArray();
    for (const core::Disturbance& d : r.noticed) {
      w.beginObject();
      if (d.kind != core::Disturbance::Kind::Displace) {
        w.key("kind").value(d.kind == core::Disturbance::Kind::Stall  ? "stall"
                            : d.kind == core::Disturbance::Kind::Join ? "joined"
                                                                      : "left");
        w.key("robot").value(p.robot(d.robot).name);
      } else {
        w.key("kind").value("displaced");
        w.key("object").value(p.object(d.object).name);
      }
      if (d.to.valid()) w.key("region").value(p.workspace.regionName(d.to));
      w.key("after").value(d.after);
      w.endObject();
    }
    w.endArray();
    w.key("closed").beginArray();
    for (core::RegionId c : r.blocked) w.value(p.workspace.regionName(c));
    w.endArray();
  }
  w.key("stats").beginObject();
  w.key("states_expanded").value(r.statesExpanded);
  w.key("states_stored").value(r.statesStored);
  w.key("seconds").value(r.seconds);
  w.endObject();
  w.endObject();
  return w.str() + "\n";
}

std::string planText(const core::Problem& p, const core::PlanResult& r) {
  std::ostringstream o;
  o << "scenario " << p.name << "  planner " << r.planner << "  "
    << (r.satisfied ? "satisfied" : "NOT satisfied") << "  team cost "
    << JsonWriter::number(r.cost);
  if (r.lasso) o << "  cycle cost " << JsonWriter::number(r.cycleCost);
  o << "\n";
  if (!r.satisfied) o << "reason: " << r.reason << "\n";
  if (r.lowerBound) o << boundLine(r.cost, *r.lowerBound, r.satisfied) << "\n";
  o << planOrderNote(p, r);
  o << "\n";
  std::size_t nameW = 5, specW = 4;
  for (const auto& rb : p.robots) {
    nameW = std::max(nameW, rb.name.size());
    specW = std::max(specW, rb.specText.size());
  }
  specW = std::min<std::size_t>(specW, 48);
  auto pad = [](std::string s, std::size_t w) {
    if (s.size() > w) s = s.substr(0, w - 3) + "...";
    return s + std::string(w - s.size() + 2, ' ');
  };
  o << pad("robot", nameW) << pad("start", 8) << pad("spec", specW) << pad("cost", 6)
    << (r.lasso ? pad("cycle", 6) : "") << "satisfied\n";
  for (std::size_t i = 0; i < p.robots.size(); ++i) {
    const auto& rb = p.robots[i];
    o << pad(rb.name, nameW) << pad(p.workspace.regionName(rb.start), 8) << pad(rb.specText, specW)
      << pad(JsonWriter::number(i < r.robotCost.size() ? r.robotCost[i] : 0.0), 6)
      << (r.lasso
              ? pad(JsonWriter::number(i < r.robotCycleCost.size() ? r.robotCycleCost[i] : 0.0), 6)
              : "")
      << (i < r.robotSatisfied.size() && r.robotSatisfied[i] ? "yes" : "no") << "\n";
  }
  o << "\nevents (" << r.events.size() << "):\n";
  for (std::size_t k = 0; k < r.events.size(); ++k) {
    char num[32];
    std::snprintf(num, sizeof num, "%4zu  ", k + 1);
    o << num << core::describe(p, r.events[k]) << "\n";
  }
  if (r.lasso) {
    o << "\ncycle (" << r.cycle.size() << " events, repeated forever";
    o << (r.cycle.empty() ? ": the team stays where the events leave it):\n" : "):\n");
    for (std::size_t k = 0; k < r.cycle.size(); ++k) {
      char num[32];
      std::snprintf(num, sizeof num, "%4zu  ", k + 1);
      o << num << core::describe(p, r.cycle[k]) << "\n";
    }
  }
  char stats[160];
  std::snprintf(stats, sizeof stats, "\nsearch: %zu states expanded, %zu stored, %.3f s\n",
                r.statesExpanded, r.statesStored, r.seconds);
  o << stats;
  return o.str();
}

std::string boundLine(double cost, double lowerBound, bool satisfied) {
  if (std::isinf(lowerBound)) return "lower bound infinite (no run can satisfy every spec)";
  std::string line = "lower bound " + JsonWriter::number(lowerBound);
  if (!satisfied) return line;
  if (lowerBound <= 0.0) return line + (cost <= 0.0 ? "  gap 1 (optimal)" : "");
  char gap[64];
  std::snprintf(gap, sizeof gap, "  gap %.3f (cost / lower bound)", cost / lowerBound);
  return line + gap + (cost <= lowerBound ? ", optimal" : "");
}

}  // namespace lockstep::apps
