#include "tests/support/lasso_checker.hpp"

#include <cmath>
#include <vector>

#include "core/ltl/syntax.hpp"
#include "tests/support/lasso_eval.hpp"

namespace lockstep::testing {
namespace {

using core::TeamState;
using core::ltl::SyntaxNode;
using core::ltl::SyntaxOp;

bool atomIn(const core::Problem& p, std::size_t robot, const SyntaxNode& a, const TeamState& s) {
  auto region = [&](const std::string& n) { return p.workspace.regionName(s.robotAt[robot]) == n; };
  switch (a.op) {
    case SyntaxOp::At:
      return region(a.name1);
    case SyntaxOp::Carry: {
      const core::ObjectId c = s.carrying[robot];
      return c.valid() && p.object(c).name == a.name1;
    }
    case SyntaxOp::In:
      for (std::size_t o = 0; o < p.objects.size(); ++o)
        if (p.objects[o].name == a.name1)
          return s.objectAt[o].valid() && p.workspace.regionName(s.objectAt[o]) == a.name2;
      return false;
    default:
      return false;
  }
}

}  // namespace

std::string checkLasso(const core::Problem& p, const core::PlanResult& plan) {
  std::vector<TeamState> states{TeamState::initial(p)};
  double prefixCost = 0.0, cycleCost = 0.0;
  auto play = [&](const std::vector<core::Event>& events, double& cost) -> std::string {
    for (std::size_t i = 0; i < events.size(); ++i) {
      TeamState next = states.back();
      if (auto err = core::applyEvent(p, next, events[i]))
        return "event " + std::to_string(i) + " is illegal: " + *err;
      cost += core::actionCost(p.robot(events[i].robot).costs, events[i].kind);
      states.push_back(std::move(next));
    }
    return {};
  };
  if (std::string e = play(plan.events, prefixCost); !e.empty()) return "prefix: " + e;
  const std::size_t k = states.size() - 1;  // s_k
  if (std::string e = play(plan.cycle, cycleCost); !e.empty()) return "cycle: " + e;
  if (!(states.back() == states[k])) return "the cycle does not bring the team back to s_k";
  if (std::abs(prefixCost - plan.cost) > 1e-9) return "the prefix cost is not the plan's cost";
  if (std::abs(cycleCost - plan.cycleCost) > 1e-9) return "the cycle cost is not the plan's";
  // The word: s0 .. s_{k-1}, then s_k .. s_{k+m-1} forever (s_k alone for an empty cycle).
  const std::size_t cycleLen = plan.cycle.empty() ? 1 : plan.cycle.size();
  for (std::size_t r = 0; r < p.robots.size(); ++r) {
    const core::ltl::SyntaxTree tree = core::ltl::parseLtl(p.robots[r].specText);
    if (!tree.ok()) return "the spec of " + p.robots[r].name + " does not parse";
    const bool holds = holdsOnLasso(tree, k, cycleLen, [&](const SyntaxNode& a, std::size_t i) {
      return atomIn(p, r, a, states[i]);
    });
    if (!holds) return "the spec of " + p.robots[r].name + " does not hold on the lasso";
  }
  return {};
}

}  // namespace lockstep::testing
