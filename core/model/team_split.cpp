#include "core/model/team_split.hpp"

#include <type_traits>
#include <utility>

#include "core/ltl/dfa.hpp"
#include "core/ltl/syntax.hpp"
#include "core/model/run.hpp"

namespace lockstep::core {
namespace {

using ltl::Atom;
using ltl::AtomKind;
using ltl::SyntaxOp;
using ltl::SyntaxTree;

// The atom an atom node of a parsed spec names, when its names resolve.
std::optional<Atom> atomOf(const Problem& p, const ltl::SyntaxNode& n) {
  Atom a;
  if (n.op == SyntaxOp::At) {
    a.kind = AtomKind::At;
    const auto r = p.workspace.findRegion(n.name1);
    if (!r) return std::nullopt;
    a.region = *r;
    return a;
  }
  const auto o = p.findObject(n.name1);
  if (!o) return std::nullopt;
  a.object = *o;
  if (n.op == SyntaxOp::Carry) {
    a.kind = AtomKind::Carry;
    return a;
  }
  a.kind = AtomKind::In;
  const auto r = p.workspace.findRegion(n.name2);
  if (!r) return std::nullopt;
  a.region = *r;
  return a;
}

// Atoms that must hold at one and the same instant for node `i` to hold (`positive`) or to fail
// (!positive): the positive literals of a conjunction, without going under temporal operators.
void sameInstant(const SyntaxTree& t, int i, bool positive, std::vector<int>& out) {
  const ltl::SyntaxNode& n = t.node(i);
  switch (n.op) {
    case SyntaxOp::At:
    case SyntaxOp::In:
    case SyntaxOp::Carry:
      if (positive) out.push_back(i);
      return;
    case SyntaxOp::Not:
      sameInstant(t, n.left, !positive, out);
      return;
    case SyntaxOp::And:
    case SyntaxOp::Or:
      if ((n.op == SyntaxOp::And) == positive) {
        sameInstant(t, n.left, positive, out);
        sameInstant(t, n.right, positive, out);
      }
      return;
    case SyntaxOp::Implies:  // a -> b fails when a holds and b fails
      if (!positive) {
        sameInstant(t, n.left, true, out);
        sameInstant(t, n.right, false, out);
      }
      return;
    default:
      return;
  }
}

// "o1 cannot be in p1 and p5 at once" for two mutually exclusive atoms of robot `r`.
std::string clash(const Problem& p, RobotId r, const Atom& a, const Atom& b) {
  const std::string& robot = p.robot(r).name;
  auto region = [&](const Atom& x) { return p.workspace.regionName(x.region); };
  auto object = [&](const Atom& x) { return p.object(x.object).name; };
  if (a.kind == AtomKind::At)
    return robot + " cannot be at " + region(a) + " and " + region(b) + " at once";
  if (a.kind == AtomKind::Carry && b.kind == AtomKind::Carry)
    return robot + " cannot carry " + object(a) + " and " + object(b) + " at once";
  if (a.kind == AtomKind::In && b.kind == AtomKind::In)
    return object(a) + " cannot be in " + region(a) + " and " + region(b) + " at once";
  const Atom& in = a.kind == AtomKind::In ? a : b;
  return object(in) + " cannot lie in " + region(in) + " while " + robot + " carries it";
}

// Why a spec no team state sequence satisfies is so: the first two atoms it needs at one
// instant that cannot hold together, read from the spec as written.
std::string explainDeadSpec(const Problem& p, RobotId r) {
  const SyntaxTree t = ltl::parseLtl(p.robot(r).specText);
  if (!t.ok()) return {};
  std::vector<std::pair<int, bool>> stack{{t.root, true}};
  std::vector<int> atoms;
  while (!stack.empty()) {
    const auto [i, positive] = stack.back();
    stack.pop_back();
    atoms.clear();
    sameInstant(t, i, positive, atoms);
    for (std::size_t x = 0; x < atoms.size(); ++x) {
      for (std::size_t y = x + 1; y < atoms.size(); ++y) {
        const auto a = atomOf(p, t.node(atoms[x])), b = atomOf(p, t.node(atoms[y]));
        if (a && b && ltl::mutuallyExclusive(*a, *b)) return clash(p, r, *a, *b);
      }
    }
    const ltl::SyntaxNode& n = t.node(i);
    const bool flipsLeft = n.op == SyntaxOp::Not || n.op == SyntaxOp::Implies;
    if (n.right >= 0) stack.push_back({n.right, positive});
    if (n.left >= 0) stack.push_back({n.left, flipsLeft ? !positive : positive});
  }
  return {};
}

bool leaves(const Problem& p, RobotId r) {
  for (const Disturbance& d : p.disturbances)
    if (d.kind == Disturbance::Kind::Leave && d.robot == r) return true;
  return false;
}

}  // namespace

std::string impossibleSpecReason(const Problem& p, ltl::FormulaStore& store, RobotId r) {
  const RobotDef& robot = p.robot(r);
  ltl::Dfa dfa(store, robot.spec);
  if (dfa.dead(ltl::Dfa::kInitial)) {
    const std::string why = explainDeadSpec(p, r);
    return why.empty() ? "no sequence of states of the team satisfies it" : why;
  }
  // The first letter is the initial state's; disturbances at 0 events or a later join change it.
  if (!robot.initiallyPresent || !p.disturbances.empty()) return {};
  const TeamState s = TeamState::initial(p);
  if (dfa.dead(dfa.step(ltl::Dfa::kInitial, letterOf(store, dfa, r, s))))
    return "the initial state already violates it (" + robot.name + " starts in " +
           p.workspace.regionName(robot.start) + ")";
  return {};
}

TeamSplit splitTeam(const Problem& p) {
  TeamSplit split;
  split.leftOut.resize(p.robots.size());
  ltl::FormulaStore store = p.formulas;
  bool any = false;
  for (std::size_t i = 0; i < p.robots.size(); ++i) {
    const RobotId r = RobotId::fromIndex(i);
    if (leaves(p, r)) continue;
    split.leftOut[i] = impossibleSpecReason(p, store, r);
    any = any || !split.leftOut[i].empty();
  }
  if (!any) {
    for (std::size_t i = 0; i < p.robots.size(); ++i)
      split.keptIds.push_back(RobotId::fromIndex(i));
    return split;
  }
  Problem kept{p.name, p.workspace, {}, p.objects, p.formulas, p.physics, {}, {}};
  std::vector<RobotId> newId(p.robots.size());
  for (std::size_t i = 0; i < p.robots.size(); ++i) {
    if (!split.leftOut[i].empty()) continue;
    newId[i] = RobotId::fromIndex(kept.robots.size());
    kept.robots.push_back(p.robots[i]);
    split.keptIds.push_back(RobotId::fromIndex(i));
  }
  for (Disturbance d : p.disturbances) {
    if (d.kind != Disturbance::Kind::Displace) {
      if (!newId[d.robot.index()].valid()) continue;  // the join of a robot left out
      d.robot = newId[d.robot.index()];
    }
    kept.disturbances.push_back(d);
  }
  for (Fault f : p.faults) {
    if (!newId[f.robot.index()].valid()) continue;  // a fault of a robot left out
    f.robot = newId[f.robot.index()];
    kept.faults.push_back(f);
  }
  split.kept = std::move(kept);
  return split;
}

PlanResult widenResult(const Problem& whole, const TeamSplit& split, PlanResult result) {
  if (!split.any()) return result;
  const std::size_t n = whole.robots.size();
  PlanResult w = std::move(result);
  for (Event& e : w.events) e.robot = split.keptIds[e.robot.index()];
  for (Disturbance& d : w.noticed)
    if (d.kind != Disturbance::Kind::Displace) d.robot = split.keptIds[d.robot.index()];
  auto spread = [&](const auto& values, auto fill) {
    std::vector<std::decay_t<decltype(fill)>> out(n, fill);
    for (std::size_t k = 0; k < values.size() && k < split.keptIds.size(); ++k)
      out[split.keptIds[k].index()] = values[k];
    return out;
  };
  w.robotCost = spread(w.robotCost, 0.0);
  w.robotSatisfied = spread(w.robotSatisfied, false);
  if (!w.robotPresent.empty()) w.robotPresent = spread(w.robotPresent, true);
  if (!w.robotReason.empty()) w.robotReason = spread(w.robotReason, std::string());
  w.robotReason.resize(n);
  std::string reason;
  for (std::size_t i = 0; i < n; ++i) {
    if (split.leftOut[i].empty()) continue;
    w.robotReason[i] = split.leftOut[i];
    reason += (reason.empty() ? "" : "; ") + whole.robots[i].name +
              " left out: its spec cannot hold (" + split.leftOut[i] + ")";
  }
  if (!w.satisfied && !w.reason.empty()) reason += "; " + w.reason;
  w.satisfied = false;
  w.reason = std::move(reason);
  return w;
}

}  // namespace lockstep::core
