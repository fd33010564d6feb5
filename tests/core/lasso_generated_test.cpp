// Generated full-LTL teams (patrols, shuttles, keep-out zones, object keep-outs, responses,
// co-safe deliveries, mixed): every planner's lasso is replayed by the independent checker,
// and the decentralized cycle cost is compared with the exact least lasso's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "core/baseline/centralized.hpp"
#include "core/coord/decentralized.hpp"
#include "maps/scenario_loader.hpp"
#include "tests/support/lasso_checker.hpp"

namespace lockstep::core {
namespace {

struct Generated {
  std::string yaml;
  bool anyNotCoSafe = false;
};

// A random team on a free grid of w x h cells (p1 .. p(w h), row by row) with 1 to maxRobots
// robots and 0 to maxObjects objects; specs from the patterns people write for warehouses, some of
// them co-safe.
Generated generate(std::mt19937& rng, int w, int h, int maxRobots, int maxObjects) {
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  const int cells = w * h;
  auto cell = [&] { return "p" + std::to_string(1 + pick(cells)); };
  std::string row(static_cast<std::size_t>(w), '.');
  std::string grid = row;
  for (int y = 1; y < h; ++y) grid += "\\n" + row;
  Generated g;
  g.yaml = "map: {grid: \"" + grid + "\"}\n";
  const int objects = pick(maxObjects + 1);
  if (objects > 0) {
    g.yaml += "objects:\n";
    for (int o = 1; o <= objects; ++o)
      g.yaml += "  - {name: o" + std::to_string(o) + ", start: " + cell() + "}\n";
  }
  auto object = [&] { return "o" + std::to_string(1 + pick(objects)); };
  const int robots = 1 + pick(maxRobots);
  g.yaml += "robots:\n";
  for (int r = 1; r <= robots; ++r) {
    std::string spec;
    const int kind = objects > 0 ? pick(8) : pick(4);
    switch (kind) {
      case 0:
        spec = "G F at(" + cell() + ") & G F at(" + cell() + ")";
        break;
      case 1:
        spec = "G F at(" + cell() + ") & G !at(" + cell() + ")";
        break;
      case 2:
        spec = "G (at(" + cell() + ") -> F at(" + cell() + ")) & G F at(" + cell() + ")";
        break;
      case 3:
        spec = "F at(" + cell() + ")";  // co-safe
        break;
      case 4: {
        const std::string o = object();
        spec = "G F in(" + o + ", " + cell() + ") & G F in(" + o + ", " + cell() + ")";
        break;
      }
      case 5:
        spec = "G !in(" + object() + ", " + cell() + ") & G F at(" + cell() + ")";
        break;
      case 6:
        spec = "F in(" + object() + ", " + cell() + ")";  // co-safe
        break;
      default: {
        const std::string o = object();
        spec = "G F in(" + o + ", " + cell() + ") & G (carry(" + o + ") -> !at(" + cell() + "))";
        break;
      }
    }
    if (kind != 3 && kind != 6) g.anyNotCoSafe = true;
    g.yaml +=
        "  - {name: r" + std::to_string(r) + ", start: " + cell() + ", spec: '" + spec + "'}\n";
  }
  return g;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2.0;
}

TEST(LassoGenerated, EveryPlannersLassosReplayAndDecentralizedIsCloseToTheExactOptimum) {
  // 3 x 3 grids with up to 2 robots and 2 objects, and 4 x 3 grids with up to 3 robots and no
  // objects (the exact search of larger teams takes minutes); seed fixed. The exact planner's least
  // lasso is a lower bound for every other planner's (cycle cost, then prefix cost); a
  // decentralized lasso may be missing only where the exact one needs moves of the robots' own
  // objects that the decentralized restriction of drops forbids, which these patterns never need.
  std::mt19937 rng(15015);
  std::vector<double> ratios;
  int exactStopped = 0;  // the exact search reached its bound
  int planned = 0, exactFound = 0, decentralizedFound = 0, selfishFound = 0, equal = 0;
  std::vector<double> prefixRatios;
  for (int round = 0; round < 150; ++round) {
    const Generated g = round < 100 ? generate(rng, 3, 3, 2, 2) : generate(rng, 4, 3, 3, 0);
    if (!g.anyNotCoSafe) continue;
    const Problem p =
        maps::loadScenarioFromString(g.yaml, "generated.yaml", ".", {.fullLtl = true});
    search::SearchOptions small;
    small.maxStates = 150'000;
    const PlanResult exact = baseline::planCentralized(p, small);
    const PlanResult d = coord::planDecentralized(p);
    const PlanResult s = baseline::planSelfish(p);
    ++planned;
    for (const PlanResult* r : {&exact, &d, &s}) {
      EXPECT_TRUE(r->lasso) << g.yaml;
      if (r->satisfied) {
        EXPECT_EQ(testing::checkLasso(p, *r), "") << r->planner << "\n" << g.yaml;
      }
    }
    decentralizedFound += d.satisfied;
    selfishFound += s.satisfied;
    if (!exact.satisfied && exact.reason.find("cannot") == std::string::npos) ++exactStopped;
    if (!exact.satisfied) {
      // The exact search is complete: with no lasso of the team, none of the others has one.
      if (exact.reason.find("cannot") != std::string::npos) {
        EXPECT_FALSE(d.satisfied) << g.yaml;
        EXPECT_FALSE(s.satisfied) << g.yaml;
      }
      continue;
    }
    ++exactFound;
    EXPECT_TRUE(d.satisfied) << d.reason << "\n" << g.yaml;
    if (!d.satisfied) continue;
    const auto opt = std::make_pair(exact.cycleCost, exact.cost);
    EXPECT_LE(opt, std::make_pair(d.cycleCost, d.cost)) << g.yaml;
    if (s.satisfied) {
      EXPECT_LE(opt, std::make_pair(s.cycleCost, s.cost)) << g.yaml;
    }
    equal += d.cycleCost == exact.cycleCost;
    if (exact.cycleCost > 0) ratios.push_back(d.cycleCost / exact.cycleCost);
    if (exact.cost > 0) prefixRatios.push_back(d.cost / exact.cost);
  }
  ASSERT_GE(exactFound, 40);
  ASSERT_FALSE(ratios.empty());
  std::printf(
      "%d generated full-LTL teams: exact %d (%d stopped at the bound), decentralized %d, selfish "
      "%d "
      "with a lasso; "
      "decentralized cycle cost equal to the exact optimum in %d of %d; over the %zu with a "
      "non-empty optimal cycle, decentralized / exact cycle cost: median %.3f, worst %.3f; over "
      "the "
      "%zu with a non-empty optimal prefix, prefix cost: median %.3f, worst %.3f\n",
      planned, exactFound, exactStopped, decentralizedFound, selfishFound, equal, exactFound,
      ratios.size(), median(ratios), *std::max_element(ratios.begin(), ratios.end()),
      prefixRatios.size(), median(prefixRatios),
      *std::max_element(prefixRatios.begin(), prefixRatios.end()));
}

}  // namespace
}  // namespace lockstep::core
