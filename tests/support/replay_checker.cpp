#include "tests/support/replay_checker.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>

#include "tests/support/trace_semantics.hpp"

namespace lockstep::testing {

bool ReplayVerdict::allSatisfied() const {
  return legal && std::all_of(satisfied.begin(), satisfied.end(), [](bool b) { return b; });
}

namespace {

// The team's state by name; "" means nowhere / nothing.
struct NamedState {
  std::map<std::string, std::string> robotAt, carrying, objectAt;
};

bool adjacent(const core::Workspace& ws, const std::string& a, const std::string& b) {
  auto ra = ws.findRegion(a), rb = ws.findRegion(b);
  if (!ra || !rb) return false;
  const core::Cell ca = ws.cellOf(*ra), cb = ws.cellOf(*rb);
  return std::abs(ca.row - cb.row) + std::abs(ca.col - cb.col) == 1;
}

}  // namespace

ReplayVerdict checkReplay(const core::Problem& p, const std::vector<NamedEvent>& events) {
  ReplayVerdict v;
  NamedState s;
  for (const auto& r : p.robots) {
    s.robotAt[r.name] = p.workspace.regionName(r.start);
    s.carrying[r.name] = "";
    v.robotCost.push_back(0.0);
  }
  for (const auto& o : p.objects) s.objectAt[o.name] = p.workspace.regionName(o.start);
  // Team membership: 1 present, 2 leaving (may only drop), 0 absent.
  std::map<std::string, int> member;
  std::map<std::string, std::size_t> joinedAt;  // index into `word`
  for (const auto& r : p.robots) {
    member[r.name] = r.initiallyPresent ? 1 : 0;
    joinedAt[r.name] = 0;
  }
  std::vector<NamedState> word;
  std::size_t nextDisturbance = 0;
  auto disturb = [&](std::size_t done) {
    bool any = false;
    while (nextDisturbance < p.disturbances.size() &&
           p.disturbances[nextDisturbance].after <= done) {
      const core::Disturbance& d = p.disturbances[nextDisturbance++];
      any = true;
      if (d.kind == core::Disturbance::Kind::Leave || d.kind == core::Disturbance::Kind::Stall) {
        const std::string& n = p.robot(d.robot).name;
        member[n] = s.carrying[n].empty() ? 0 : 2;
      } else if (d.kind == core::Disturbance::Kind::Join) {
        const std::string& n = p.robot(d.robot).name;
        member[n] = 1;
        joinedAt[n] = word.size();
      } else {
        const std::string& on = p.object(d.object).name;
        for (auto& [rn, held] : s.carrying)
          if (held == on) {
            held = "";
            if (member[rn] == 2) member[rn] = 0;
          }
        s.objectAt[on] = p.workspace.regionName(d.to);
      }
    }
    return any;
  };
  disturb(0);
  word.push_back(s);
  for (std::size_t k = 0; k < events.size() && v.legal; ++k) {
    const NamedEvent& e = events[k];
    auto bad = [&](const std::string& why) {
      v.legal = false;
      v.error = "event " + std::to_string(k + 1) + ": " + why;
    };
    auto rit =
        std::find_if(p.robots.begin(), p.robots.end(), [&](auto& r) { return r.name == e.robot; });
    if (rit == p.robots.end()) {
      bad("unknown robot " + e.robot);
      break;
    }
    const std::size_t ri = static_cast<std::size_t>(rit - p.robots.begin());
    if (member[e.robot] == 0 || (member[e.robot] == 2 && e.action != "drop")) {
      bad(e.robot + " is not part of the team");
      break;
    }
    std::string& at = s.robotAt[e.robot];
    std::string& held = s.carrying[e.robot];
    if (e.action == "move") {
      if (e.from != at) {
        bad(e.robot + " is in " + at + ", not " + e.from);
        break;
      }
      if (!adjacent(p.workspace, e.from, e.to)) {
        bad(e.from + " and " + e.to + " are not adjacent");
        break;
      }
      at = e.to;
      v.robotCost[ri] += rit->costs.move;
    } else if (e.action == "pick") {
      if (!s.objectAt.count(e.object)) {
        bad("unknown object " + e.object);
        break;
      }
      if (!held.empty()) {
        bad(e.robot + " already carries " + held);
        break;
      }
      if (e.region != at) {
        bad(e.robot + " is not in " + e.region);
        break;
      }
      if (s.objectAt[e.object] != at) {
        bad(e.object + " is not in " + at);
        break;
      }
      held = e.object;
      s.objectAt[e.object] = "";
      v.robotCost[ri] += rit->costs.pick;
    } else if (e.action == "drop") {
      if (held != e.object || held.empty()) {
        bad(e.robot + " does not carry " + e.object);
        break;
      }
      if (e.region != at) {
        bad(e.robot + " is not in " + e.region);
        break;
      }
      held = "";
      s.objectAt[e.object] = at;
      v.robotCost[ri] += rit->costs.drop;
      if (member[e.robot] == 2) member[e.robot] = 0;
    } else {
      bad("unknown action " + e.action);
      break;
    }
    word.push_back(s);
    if (disturb(k + 1)) word.push_back(s);
  }
  for (double c : v.robotCost) v.cost += c;
  for (const auto& r : p.robots) {
    if (member[r.name] == 0) {  // left the team (or never joined): its spec no longer counts
      v.satisfied.push_back(v.legal);
      v.present.push_back(false);
      continue;
    }
    v.present.push_back(true);
    const std::size_t from = joinedAt[r.name];
    const auto tree = core::ltl::parseLtl(r.specText);
    const bool ok =
        tree.ok() &&
        holdsOnWord(tree, word.size() - from, [&](const core::ltl::SyntaxNode& a, std::size_t i) {
          const NamedState& w = word[from + i];
          switch (a.op) {
            case core::ltl::SyntaxOp::At:
              return w.robotAt.at(r.name) == a.name1;
            case core::ltl::SyntaxOp::In:
              return w.objectAt.count(a.name1) && w.objectAt.at(a.name1) == a.name2;
            default:
              return w.carrying.at(r.name) == a.name1;
          }
        });
    v.satisfied.push_back(ok && v.legal);
  }
  return v;
}

std::vector<NamedEvent> toNamed(const core::Problem& p, const std::vector<core::Event>& events) {
  std::vector<NamedEvent> out;
  for (const auto& e : events) {
    NamedEvent n;
    n.robot = p.robot(e.robot).name;
    switch (e.kind) {
      case core::ActionKind::Move:
        n.action = "move";
        n.from = p.workspace.regionName(e.from);
        n.to = p.workspace.regionName(e.to);
        break;
      case core::ActionKind::Pick:
      case core::ActionKind::Drop:
        n.action = e.kind == core::ActionKind::Pick ? "pick" : "drop";
        n.object = p.object(e.object).name;
        n.region = p.workspace.regionName(e.from);
        break;
    }
    out.push_back(n);
  }
  return out;
}

}  // namespace lockstep::testing
