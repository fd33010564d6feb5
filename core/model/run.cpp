#include "core/model/run.hpp"

#include <algorithm>

namespace lockstep::core {

TeamState TeamState::initial(const Problem& p) {
  TeamState s;
  for (const auto& r : p.robots) {
    s.robotAt.push_back(r.start);
    s.carrying.emplace_back();
    s.present.push_back(r.initiallyPresent ? 1 : 0);
  }
  for (const auto& o : p.objects) s.objectAt.push_back(o.start);
  return s;
}

RobotId TeamState::holder(ObjectId o) const {
  for (std::size_t i = 0; i < carrying.size(); ++i)
    if (carrying[i] == o) return RobotId::fromIndex(i);
  return {};
}

std::optional<std::string> applyEvent(const Problem& p, TeamState& s, const Event& e) {
  if (!e.robot.valid() || e.robot.index() >= s.robotAt.size()) return "unknown robot";
  const std::string& rn = p.robot(e.robot).name;
  const RegionId at = s.robotAt[e.robot.index()];
  const std::uint8_t presence =
      e.robot.index() < s.present.size() ? s.present[e.robot.index()] : std::uint8_t{1};
  if (presence == 0) return rn + " is not part of the team";
  if (presence == 2 && e.kind != ActionKind::Drop) return rn + " is leaving the team";
  switch (e.kind) {
    case ActionKind::Move: {
      if (e.from != at) return rn + " is not in " + p.workspace.regionName(e.from);
      auto nb = p.workspace.neighbours(at);
      if (!e.to.valid() || std::find(nb.begin(), nb.end(), e.to) == nb.end())
        return rn + " cannot move from " + p.workspace.regionName(at) +
               " to a region that is not adjacent";
      s.robotAt[e.robot.index()] = e.to;
      return std::nullopt;
    }
    case ActionKind::Pick: {
      if (!e.object.valid() || e.object.index() >= s.objectAt.size()) return "unknown object";
      const std::string& on = p.object(e.object).name;
      if (s.carrying[e.robot.index()].valid()) return rn + " already carries an object";
      if (s.objectAt[e.object.index()] != at) return on + " does not lie in " + rn + "'s region";
      s.carrying[e.robot.index()] = e.object;
      s.objectAt[e.object.index()] = RegionId();
      return std::nullopt;
    }
    case ActionKind::Drop: {
      if (!e.object.valid() || e.object.index() >= s.objectAt.size()) return "unknown object";
      if (s.carrying[e.robot.index()] != e.object)
        return rn + " does not carry " + p.object(e.object).name;
      s.carrying[e.robot.index()] = ObjectId();
      s.objectAt[e.object.index()] = at;
      if (presence == 2) s.present[e.robot.index()] = 0;
      return std::nullopt;
    }
  }
  return "unknown action";
}

void applyDisturbance(TeamState& s, const Disturbance& d) {
  switch (d.kind) {
    case Disturbance::Kind::Leave:
    case Disturbance::Kind::Stall:
      s.present[d.robot.index()] = s.carrying[d.robot.index()].valid() ? 2 : 0;
      return;
    case Disturbance::Kind::Join:
      s.present[d.robot.index()] = 1;
      return;
    case Disturbance::Kind::Displace: {
      const RobotId h = s.holder(d.object);
      if (h.valid()) {
        s.carrying[h.index()] = ObjectId();
        if (s.present[h.index()] == 2) s.present[h.index()] = 0;
      }
      s.objectAt[d.object.index()] = d.to;
      return;
    }
  }
}

bool holds(const ltl::Atom& atom, RobotId robot, const TeamState& s) {
  switch (atom.kind) {
    case ltl::AtomKind::At:
      return s.robotAt[robot.index()] == atom.region;
    case ltl::AtomKind::In:
      return s.objectAt[atom.object.index()] == atom.region;
    case ltl::AtomKind::Carry:
      return s.carrying[robot.index()] == atom.object;
  }
  return false;
}

std::uint64_t letterOf(const ltl::FormulaStore& store, const ltl::Dfa& dfa, RobotId robot,
                       const TeamState& s) {
  std::uint64_t letter = 0;
  const auto atoms = dfa.atoms();
  for (std::size_t i = 0; i < atoms.size(); ++i)
    if (holds(store.atomInfo(atoms[i]), robot, s)) letter |= std::uint64_t{1} << i;
  return letter;
}

const char* actionName(ActionKind k) {
  switch (k) {
    case ActionKind::Move:
      return "move";
    case ActionKind::Pick:
      return "pick";
    case ActionKind::Drop:
      return "drop";
  }
  return "?";
}

double actionCost(const Costs& c, ActionKind k) {
  switch (k) {
    case ActionKind::Move:
      return c.move;
    case ActionKind::Pick:
      return c.pick;
    case ActionKind::Drop:
      return c.drop;
  }
  return 0.0;
}

bool RunReport::allSatisfied() const {
  if (!legal) return false;
  for (std::size_t i = 0; i < robotSatisfied.size(); ++i)
    if (!robotSatisfied[i] && (i >= robotPresent.size() || robotPresent[i])) return false;
  return true;
}

std::string describe(const Problem& p, const Event& e) {
  const std::string& rn = p.robot(e.robot).name;
  switch (e.kind) {
    case ActionKind::Move:
      return rn + " move " + p.workspace.regionName(e.from) + " -> " + p.workspace.regionName(e.to);
    case ActionKind::Pick:
      return rn + " pick " + p.object(e.object).name + " in " + p.workspace.regionName(e.from);
    case ActionKind::Drop:
      return rn + " drop " + p.object(e.object).name + " in " + p.workspace.regionName(e.from);
  }
  return "?";
}

}  // namespace lockstep::core
