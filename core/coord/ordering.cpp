#include "core/coord/ordering.hpp"

#include <algorithm>
#include <cassert>
#include <functional>
#include <limits>
#include <unordered_set>

namespace lockstep::core::coord {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct BranchAndBound {
  const ObjectRequests& req;
  std::size_t length;
  std::ptrdiff_t last;  // the request committed before this window, or -1
  std::vector<std::uint8_t> used;
  std::vector<std::size_t> seq, best;
  double bestCost = kInf;

  // Request j keeps its robot's order when every earlier action of that robot is placed.
  bool ready(std::size_t j) const {
    for (std::size_t k = 0; k < req.who.size(); ++k)
      if (!used[k] && req.who[k].first == req.who[j].first && req.who[k].second < req.who[j].second)
        return false;
    return true;
  }
  void dfs(double cost) {
    if (cost >= bestCost) return;  // costs are non-negative: prune
    if (seq.size() == length) {
      bestCost = cost;
      best = seq;
      return;
    }
    for (std::size_t j = 0; j < req.who.size(); ++j) {
      if (used[j] || !ready(j)) continue;
      const double c = !seq.empty() ? req.after[seq.back()][j]
                       : last >= 0  ? req.after[static_cast<std::size_t>(last)][j]
                                    : req.cost0[j];
      used[j] = 1;
      seq.push_back(j);
      dfs(cost + c);
      seq.pop_back();
      used[j] = 0;
    }
  }
};

}  // namespace

std::vector<std::size_t> orderRequests(const ObjectRequests& req, std::size_t horizon,
                                       double* cost) {
  const std::size_t n = req.who.size();
  std::vector<std::size_t> order;
  std::vector<std::uint8_t> used(n, 0);
  double total = 0.0;
  horizon = std::max<std::size_t>(horizon, 1);
  while (order.size() < n) {
    // Each window continues from the last committed request.
    const std::ptrdiff_t last = order.empty() ? -1 : static_cast<std::ptrdiff_t>(order.back());
    BranchAndBound bb{req, std::min(horizon, n - order.size()), last, used, {}, {}, kInf};
    bb.dfs(0.0);
    if (bb.best.empty()) {  // only infinite costs: keep the robots' own order
      for (std::size_t j = 0; j < n; ++j)
        if (!used[j] && bb.ready(j)) {
          bb.best = {j};
          bb.bestCost = kInf;
          break;
        }
    }
    assert(!bb.best.empty());
    for (std::size_t j : bb.best) {
      used[j] = 1;
      order.push_back(j);
    }
    total += bb.bestCost;
  }
  if (cost) *cost = total;
  return order;
}

DeadlockResult removeDeadlocks(
    const std::vector<RobotSchedule>& robots,
    const std::vector<std::vector<std::pair<RobotId, std::size_t>>>& sequences,
    std::size_t maxNodes) {
  DeadlockResult res;
  const std::size_t nObjects = sequences.size();
  std::vector<std::size_t> progress(robots.size(), 0);
  std::vector<std::vector<std::uint8_t>> done(nObjects);
  for (std::size_t o = 0; o < nObjects; ++o) done[o].assign(sequences[o].size(), 0);
  // position of each object action in its sequence
  // Per robot action: (sequence, position in it), or -1.
  std::vector<std::vector<std::pair<std::ptrdiff_t, std::ptrdiff_t>>> where(robots.size());
  for (std::size_t r = 0; r < robots.size(); ++r)
    where[r].assign(robots[r].object.size(), {-1, -1});
  for (std::size_t o = 0; o < nObjects; ++o)
    for (std::size_t k = 0; k < sequences[o].size(); ++k) {
      const auto [r, pos] = sequences[o][k];
      assert(r.index() < robots.size() && pos < robots[r.index()].object.size());
      where[r.index()][pos] = {static_cast<std::ptrdiff_t>(o), static_cast<std::ptrdiff_t>(k)};
    }
  auto lockedByOthers = [&](ObjectId o, std::size_t self) {
    for (std::size_t r = 0; r < robots.size(); ++r) {
      if (r == self) continue;
      const auto& l = robots[r].locks[progress[r]];
      if (std::find(l.begin(), l.end(), o) != l.end()) return true;
    }
    return false;
  };
  struct VecHash {
    std::size_t operator()(const std::vector<std::size_t>& v) const noexcept {
      std::size_t h = 1469598103934665603ull;
      for (std::size_t x : v) h = (h ^ x) * 1099511628211ull;
      return h;
    }
  };
  std::unordered_set<std::vector<std::size_t>, VecHash> failed;
  std::vector<std::vector<std::pair<RobotId, std::size_t>>> taken(nObjects);
  bool gaveUp = false;

  // Robots whose next action is on object o and may start now.
  auto canDo = [&](std::size_t r) {
    if (progress[r] >= robots[r].object.size()) return false;
    const ObjectId o = robots[r].object[progress[r]];
    return !o.valid() || !lockedByOthers(o, r);
  };
  std::function<bool()> dfs = [&]() -> bool {
    bool all = true;
    for (std::size_t r = 0; r < robots.size(); ++r)
      if (progress[r] < robots[r].object.size()) all = false;
    if (all) return true;
    if (failed.count(progress) != 0) return false;
    if (++res.nodes > maxNodes) {
      gaveUp = true;
      return false;
    }
    std::vector<std::size_t> candidates;
    // 1. the next action of a sequence; 2. plain moves; 3. later actions of a sequence.
    for (std::size_t o = 0; o < nObjects; ++o) {
      const auto& seq = sequences[o];
      std::size_t k = 0;
      while (k < seq.size() && done[o][k]) ++k;
      if (k == seq.size()) continue;
      const std::size_t r = seq[k].first.index();
      if (progress[r] == seq[k].second && canDo(r)) candidates.push_back(r);
    }
    for (std::size_t r = 0; r < robots.size(); ++r)
      if (progress[r] < robots[r].object.size() && !robots[r].object[progress[r]].valid())
        candidates.push_back(r);
    for (std::size_t r = 0; r < robots.size(); ++r)
      if (progress[r] < robots[r].object.size() && robots[r].object[progress[r]].valid() &&
          canDo(r) && std::find(candidates.begin(), candidates.end(), r) == candidates.end())
        candidates.push_back(r);
    for (std::size_t r : candidates) {
      const std::size_t pos = progress[r];
      const auto [sq, k] = where[r][pos];
      const auto si = static_cast<std::size_t>(sq);
      if (sq >= 0) {
        done[si][static_cast<std::size_t>(k)] = 1;
        taken[si].push_back({RobotId::fromIndex(r), pos});
      }
      ++progress[r];
      if (dfs()) return true;
      --progress[r];
      if (sq >= 0) {
        done[si][static_cast<std::size_t>(k)] = 0;
        taken[si].pop_back();
      }
      if (gaveUp) return false;
    }
    failed.insert(progress);
    return false;
  };
  res.ok = dfs();
  if (res.ok) {
    res.sequences = std::move(taken);
  } else {
    res.reason =
        gaveUp ? "deadlock removal gave up after " + std::to_string(res.nodes) + " search nodes"
               : "the locks of the plans leave no order in which every action can be done";
  }
  return res;
}

}  // namespace lockstep::core::coord
