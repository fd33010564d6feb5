#include "core/search/walk_bound.hpp"

#include <algorithm>
#include <limits>

namespace lockstep::core::search {

WalkBound::WalkBound(const Problem& problem, ltl::FormulaStore& store, const TaskTables& tables,
                     const std::vector<std::size_t>& movable, std::vector<ltl::Dfa*> dfas,
                     const std::vector<std::size_t>& dfaLimit, DistanceCache& distances,
                     JointHeuristic& heuristic)
    : store_(store),
      tables_(tables),
      movable_(movable),
      dfas_(std::move(dfas)),
      dfaLimit_(dfaLimit),
      dist_(distances),
      heuristic_(heuristic) {
  for (const TaskTables::Mover& m : tables.movers) {
    std::vector<RegionId> at;
    if (m.atRegion)
      for (std::size_t r = 0; r < problem.workspace.regionCount(); ++r)
        if (m.atRegion[r]) at.push_back(RegionId::fromIndex(r));
    atRegions_.push_back(std::move(at));
  }
  objectAut_.resize(problem.objects.size());
  for (std::size_t t = 0; t < tables.tracked.size(); ++t)
    for (std::size_t o = 0; o < problem.objects.size(); ++o)
      if (tables.tracked[t].objectUse[o]) objectAut_[o].push_back(t);
}

double WalkBound::after(const std::vector<std::size_t>& stepped) {
  for (std::size_t t : stepped) {
    ltl::Dfa& d = *dfas_[t];
    const ltl::Dfa::State next = d.step(q_[t], letterOf(store_, d, tables_.tracked[t].robot, s_));
    if (next >= dfaLimit_[t]) return 0.0;  // the search will stop there; no bound
    if (d.dead(next)) return std::numeric_limits<double>::infinity();
    q_[t] = next;
  }
  return heuristic_(s_, q_);
}

double WalkBound::operator()(const TeamState& s, const std::vector<ltl::Dfa::State>& q,
                             std::size_t a, std::uint32_t need, const ActionOrder& order) {
  const TaskTables::Mover& m = tables_.movers[a];
  const RegionId x = s.robotAt[m.robot];
  if (s.carrying[m.robot].valid()) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  auto walk = [&](RegionId to) {
    const std::uint32_t d = dist_.distance(x, to);
    return d == Workspace::kUnreachable ? -1.0 : m.move * static_cast<double>(d);
  };
  // Picks of the objects that lie somewhere.
  for (std::size_t o : movable_) {
    const RegionId y = s.objectAt[o];
    if (!y.valid() || (m.avoid && m.avoid[y.index()])) continue;
    if (!order.dependent(order.objectEvent(o), need)) continue;
    const double w = walk(y);
    if (w < 0.0 || w + m.pick >= best) continue;
    s_ = s;
    q_ = q;
    s_.robotAt[m.robot] = y;
    s_.carrying[m.robot] = ObjectId::fromIndex(o);
    s_.objectAt[o] = RegionId();
    best = std::min(best, w + m.pick + after(objectAut_[o]));
  }
  // Moves into a region its spec mentions (the walk stands outside them: entering one is an
  // event, and plain moves led here).
  if (m.tracked >= 0 && order.dependent(order.moveEvent(a), need)) {
    const std::vector<std::size_t> own{static_cast<std::size_t>(m.tracked)};
    for (RegionId v : atRegions_[a]) {
      if (m.avoid && m.avoid[v.index()]) continue;
      const double w = walk(v);
      if (w < 0.0 || w >= best) continue;
      s_ = s;
      q_ = q;
      s_.robotAt[m.robot] = v;
      best = std::min(best, w + after(own));
    }
  }
  return best;
}

}  // namespace lockstep::core::search
