#include "core/plan/lasso_score.hpp"

#include <algorithm>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/ltl/buchi.hpp"

namespace lockstep::core::plan {
namespace {

using ltl::Buchi;

// Whether the automaton accepts the word whose letters are `letters` at positions 0..n-1,
// position n-1 followed by position `loop`: the product of positions and automaton states has
// a strongly connected part, reachable from (0, initial), whose edges see every acceptance set.
bool accepts(Buchi& b, const std::vector<std::uint64_t>& letters, std::size_t loop) {
  const std::size_t n = letters.size();
  struct Edge {
    std::uint32_t to;
    std::uint64_t marks;
  };
  std::vector<std::vector<Edge>> out;
  std::unordered_map<std::uint64_t, std::uint32_t> index;
  std::vector<std::uint64_t> keyOf;
  auto node = [&](std::size_t pos, Buchi::State q) {
    const std::uint64_t k = std::uint64_t{q} << 32 | pos;
    auto [it, fresh] = index.emplace(k, static_cast<std::uint32_t>(keyOf.size()));
    if (fresh) {
      keyOf.push_back(k);
      out.emplace_back();
    }
    return it->second;
  };
  node(0, Buchi::kInitial);
  for (std::uint32_t v = 0; v < keyOf.size(); ++v) {
    const std::size_t pos = keyOf[v] & 0xffffffffu;
    const auto q = static_cast<Buchi::State>(keyOf[v] >> 32);
    const std::size_t next = pos + 1 < n ? pos + 1 : loop;
    const std::vector<Buchi::Edge> edges = b.step(q, letters[pos]);
    for (const Buchi::Edge& e : edges) {
      const std::uint32_t to = node(next, e.to);
      out[v].push_back({to, e.marks});
    }
  }
  // Tarjan's strongly connected components, iteratively.
  const std::size_t size = keyOf.size();
  std::vector<std::uint32_t> order(size, 0), low(size, 0), comp(size, UINT32_MAX);
  std::vector<bool> onStack(size, false);
  std::vector<std::uint32_t> stack;
  std::vector<std::pair<std::uint32_t, std::size_t>> call;
  std::uint32_t counter = 1, comps = 0;
  for (std::uint32_t root = 0; root < size; ++root) {
    if (order[root] != 0) continue;
    call.push_back({root, 0});
    order[root] = low[root] = counter++;
    stack.push_back(root);
    onStack[root] = true;
    while (!call.empty()) {
      auto& [v, i] = call.back();
      if (i < out[v].size()) {
        const std::uint32_t w = out[v][i++].to;
        if (order[w] == 0) {
          order[w] = low[w] = counter++;
          stack.push_back(w);
          onStack[w] = true;
          call.push_back({w, 0});
        } else if (onStack[w]) {
          low[v] = std::min(low[v], order[w]);
        }
        continue;
      }
      const std::uint32_t done = v;
      call.pop_back();
      if (!call.empty()) low[call.back().first] = std::min(low[call.back().first], low[done]);
      if (low[done] != order[done]) continue;
      std::uint32_t w = 0;
      do {
        w = stack.back();
        stack.pop_back();
        onStack[w] = false;
        comp[w] = comps;
      } while (w != done);
      ++comps;
    }
  }
  std::vector<std::uint64_t> seen(comps, 0);
  std::vector<bool> cyclic(comps, false);
  for (std::uint32_t v = 0; v < size; ++v)
    for (const Edge& e : out[v])
      if (comp[e.to] == comp[v]) {
        seen[comp[v]] |= e.marks;
        cyclic[comp[v]] = true;
      }
  for (std::uint32_t c = 0; c < comps; ++c)
    if (cyclic[c] && seen[c] == b.allMarks()) return true;
  return false;
}

}  // namespace

void scoreLasso(const Problem& p, PlanResult& result) {
  const std::size_t robots = p.robots.size();
  result.lasso = true;
  result.cost = result.cycleCost = 0.0;
  result.robotCost.assign(robots, 0.0);
  result.robotCycleCost.assign(robots, 0.0);
  result.robotPresent.assign(robots, true);
  result.robotSatisfied.assign(robots, false);
  result.satisfied = false;
  auto fail = [&](const std::string& why) {
    result.reason = result.reason.empty() ? why : result.reason + "; " + why;
  };
  std::vector<TeamState> states{TeamState::initial(p)};
  TeamState s = states.front();
  for (std::size_t part = 0; part < 2; ++part) {
    const std::vector<Event>& events = part == 0 ? result.events : result.cycle;
    for (const Event& e : events) {
      if (auto err = applyEvent(p, s, e))
        return fail(std::string(part == 0 ? "prefix" : "cycle") + " event " + describe(p, e) +
                    " is illegal: " + *err);
      const double c = actionCost(p.robot(e.robot).costs, e.kind);
      (part == 0 ? result.robotCost : result.robotCycleCost)[e.robot.index()] += c;
      (part == 0 ? result.cost : result.cycleCost) += c;
      states.push_back(s);
    }
  }
  const std::size_t loop = result.events.size();
  if (!result.cycle.empty()) {
    if (!(states.back() == states[loop]))
      return fail("the cycle does not bring the team back to the state the prefix ends in");
    states.pop_back();
  }
  ltl::FormulaStore store = p.formulas;
  std::string failing;
  for (std::size_t r = 0; r < robots; ++r) {
    Buchi b(store, p.robots[r].spec);
    std::vector<std::uint64_t> letters;
    const auto atoms = b.atoms();
    for (const TeamState& t : states) {
      std::uint64_t l = 0;
      for (std::size_t i = 0; i < atoms.size(); ++i)
        if (holds(store.atomInfo(atoms[i]), RobotId::fromIndex(r), t)) l |= 1ull << i;
      letters.push_back(l);
    }
    result.robotSatisfied[r] = accepts(b, letters, loop);
    if (!result.robotSatisfied[r]) failing += (failing.empty() ? "" : ", ") + p.robots[r].name;
  }
  result.satisfied = failing.empty();
  if (!failing.empty()) fail("the lasso does not satisfy the specs of " + failing);
}

}  // namespace lockstep::core::plan
