#include "core/search/task_tables.hpp"

#include <algorithm>

namespace lockstep::core::search {

std::vector<std::size_t> movableObjects(const Problem& problem, const SearchTask& task) {
  std::vector<std::size_t> movable;
  if (task.movable.empty() && !task.restrictObjects) {
    for (std::size_t o = 0; o < problem.objects.size(); ++o) movable.push_back(o);
    return movable;
  }
  for (ObjectId o : task.movable) movable.push_back(o.index());
  for (RobotId r : task.active)
    if (task.start.carrying[r.index()].valid())
      movable.push_back(task.start.carrying[r.index()].index());
  std::sort(movable.begin(), movable.end());
  movable.erase(std::unique(movable.begin(), movable.end()), movable.end());
  return movable;
}

TaskTables::TaskTables(const Problem& problem, const ltl::FormulaStore& store,
                       const SearchTask& task, const std::vector<const ltl::Dfa*>& dfas,
                       const KeyLayout& layout) {
  const std::size_t regions = problem.workspace.regionCount();
  std::vector<int> trackedSlot(problem.robots.size(), -1);  // per robot: index in `tracked`
  for (std::size_t t = 0; t < task.tracked.size(); ++t) {
    const RobotId r = task.tracked[t];
    trackedSlot[r.index()] = static_cast<int>(t);
    Tracked info;
    info.robot = r;
    info.atRegion.assign(regions, 0);
    info.objectUse.assign(problem.objects.size(), 0);
    for (ltl::AtomId a : dfas[t]->atoms()) {
      const ltl::Atom& atom = store.atomInfo(a);
      if (atom.kind == ltl::AtomKind::At)
        info.atRegion[atom.region.index()] = 1;
      else
        info.objectUse[atom.object.index()] = 1;
    }
    tracked.push_back(std::move(info));
  }
  objectTracked.assign(problem.objects.size(), 0);
  for (const Tracked& info : tracked)
    for (std::size_t o = 0; o < problem.objects.size(); ++o)
      if (info.objectUse[o]) objectTracked[o] = 1;
  if (!task.avoid.empty()) {
    avoid.assign(task.active.size(), std::vector<std::uint8_t>(regions, 0));
    for (const auto& [robot, region] : task.avoid)
      for (std::size_t a = 0; a < task.active.size(); ++a)
        if (task.active[a] == robot) avoid[a][region.index()] = 1;
  }
  for (std::size_t a = 0; a < task.active.size(); ++a) {
    Mover m;
    m.robot = task.active[a].index();
    m.pos = layout.robot(a);
    m.carry = layout.carry(a);
    m.tracked = trackedSlot[m.robot];
    if (m.tracked >= 0) {
      const auto& at = tracked[static_cast<std::size_t>(m.tracked)].atRegion;
      if (std::find(at.begin(), at.end(), 1) != at.end()) m.atRegion = at.data();
    }
    if (!avoid.empty()) m.avoid = avoid[a].data();
    const Costs& w = problem.robot(task.active[a]).costs;
    m.move = w.move;
    m.pick = w.pick;
    m.drop = w.drop;
    movers.push_back(m);
  }
}

}  // namespace lockstep::core::search
