#include "core/search/pick_walks.hpp"

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <limits>

// Why walksToFirstPicks is a lower bound. Take any run from state s in which only the active
// robots act and every spec holds. Let D be the objects on the floor in s whose attributable
// bound is positive: each is picked in the run, the first time where it lies in s (only
// picks and drops move objects). Every pick is preceded, for its robot, by the robot's place
// in s when it carried nothing there, or else by its last drop (a robot carries one object
// at a time, so one that carries in s drops before it picks); the empty moves between are a
// walk from there, and these walks carry nothing, so no object's attributable cost contains
// them. Link each pick to its predecessor, and each drop after which its object is picked
// again where it lies (an intermediate drop) to that re-pick. Every event has at most one
// link out and one link in (a start or drop precedes at most one pick; a pick re-picks after
// at most one drop), and a first pick has none in, so the chain of links from the first pick
// of each object of D is a path, the paths of distinct objects share no event, and each ends
// at the place in s of a robot that carries nothing there, or at some object's last drop.
// The chain's walks add up, by the triangle inequality, to at least the distance from its end
// to where o lies. When the end is the last drop, in x, of an object o' of D that must visit a
// region t (`demands`), o' was carried at least d(at(o'), t) + d(t, x); its bound claims at
// most `need(o') - pick - drop - d(at(o'), t)` of the second part, so the rest plus the walks
// is at least d(t, at(o)) less that claim. Every walk and carry costs at least the cheapest
// move. Hence the walks cost at least the cheapest assignment of the objects of D to distinct
// ends: an empty-handed active robot's place (the distance), the last drop of an object of D
// (d(t, at(o)) less the claim, or 0 when no region it must visit is known) or of an object
// not in D (0); and they are disjoint from the attributable costs.

namespace lockstep::core::search {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

bool demands(const ltl::FormulaStore& store, ltl::FormulaId f, ltl::AtomId a) {
  switch (store.op(f)) {
    case ltl::Op::Atom:
      return store.atomOf(f) == a;
    case ltl::Op::And:
      for (ltl::FormulaId k : store.kids(f))
        if (demands(store, k, a)) return true;
      return false;
    case ltl::Op::Or:
      for (ltl::FormulaId k : store.kids(f))
        if (!demands(store, k, a)) return false;
      return !store.kids(f).empty();
    case ltl::Op::Finally:
      return demands(store, store.kids(f)[0], a);
    case ltl::Op::Until:
      return demands(store, store.kids(f)[1], a);
    default:
      return false;
  }
}

namespace {

// The Hungarian method with potentials: fills scratch.rowOf (per column, 1-based, its row,
// 1-based, or 0) with a cheapest assignment of the n rows to distinct columns of the m.
void hungarian(const std::vector<double>& cost, std::size_t n, std::size_t m,
               AssignmentScratch& scratch) {
  assert(n <= m && "every row needs a column of its own");
  auto& u = scratch.u;
  auto& v = scratch.v;
  auto& minv = scratch.minv;
  auto& rowOf = scratch.rowOf;  // per column: its row (1-based), 0 for none
  auto& way = scratch.way;
  auto& used = scratch.used;
  u.assign(n + 1, 0.0);
  v.assign(m + 1, 0.0);
  rowOf.assign(m + 1, 0);
  way.assign(m + 1, 0);
  for (std::size_t i = 1; i <= n; ++i) {
    rowOf[0] = i;
    std::size_t j0 = 0;
    minv.assign(m + 1, kInf);
    used.assign(m + 1, 0);
    do {
      used[j0] = 1;
      const std::size_t i0 = rowOf[j0];
      double delta = kInf;
      std::size_t j1 = 0;
      for (std::size_t j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double c = cost[(i0 - 1) * m + (j - 1)] - u[i0] - v[j];
        if (c < minv[j]) {
          minv[j] = c;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (std::size_t j = 0; j <= m; ++j) {
        if (used[j]) {
          u[rowOf[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (rowOf[j0] != 0);
    do {
      const std::size_t j1 = way[j0];
      rowOf[j0] = rowOf[j1];
      j0 = j1;
    } while (j0 != 0);
  }
}

}  // namespace

double cheapestAssignment(const std::vector<double>& cost, std::size_t n, std::size_t m,
                          AssignmentScratch& scratch) {
  if (n == 0) return 0.0;
  if (n == 1) return *std::min_element(cost.begin(), cost.begin() + static_cast<long>(m));
  if (n == 2) {  // the common case of a search's states: every pair of distinct columns
    double best = kInf;
    for (std::size_t j = 0; j < m; ++j)
      for (std::size_t k = 0; k < m; ++k)
        if (j != k) best = std::min(best, cost[j] + cost[m + k]);
    return best;
  }
  hungarian(cost, n, m, scratch);
  const auto& rowOf = scratch.rowOf;
  double total = 0.0;
  for (std::size_t j = 1; j <= m; ++j)
    if (rowOf[j] != 0) total += cost[(rowOf[j] - 1) * m + (j - 1)];
  return total;
}

std::vector<std::size_t> cheapestColumns(const std::vector<double>& cost, std::size_t n,
                                         std::size_t m, AssignmentScratch& scratch) {
  std::vector<std::size_t> column(n);
  if (n == 0) return column;
  hungarian(cost, n, m, scratch);
  for (std::size_t j = 1; j <= m; ++j)
    if (scratch.rowOf[j] != 0) column[scratch.rowOf[j] - 1] = j - 1;
  return column;
}

double walksToFirstPicks(const Problem& p, const TeamState& s, const std::vector<RobotId>& active,
                         const std::vector<ObjectNeed>& needs, DistanceCache& dist,
                         AssignmentScratch& scratch) {
  const auto [move, pick, drop] = p.cheapestCosts(active);
  auto d = [&](RegionId a, RegionId b) {
    if (a == b) return 0.0;
    const std::uint32_t v = dist.distance(a, b);
    return v == Workspace::kUnreachable ? kInf : static_cast<double>(v);
  };
  // D: the objects every satisfying run picks.
  std::vector<std::size_t>& picked = scratch.picked;
  picked.clear();
  for (std::size_t i = 0; i < needs.size(); ++i)
    if (needs[i].need > 0.0 && s.objectAt[needs[i].object.index()].valid()) picked.push_back(i);
  const std::size_t rows = picked.size();
  // The assignment is cubic: 0.2 s for 500 objects; beyond this many, no walks are claimed.
  constexpr std::size_t kMaxAssigned = 1000;
  if (rows == 0 || rows > kMaxAssigned) return 0.0;
  // Columns: the empty-handed robots' places, the last drops of the objects of D, and (at no
  // cost) the last drops of the other objects. With as many free columns as rows, nothing.
  const std::size_t others = std::min(p.objects.size() - rows, rows);
  std::size_t zeros = others;
  for (std::size_t i : picked) zeros += needs[i].target.valid() ? 0 : 1;
  if (zeros >= rows) return 0.0;
  std::size_t free = 0;
  for (RobotId r : active)
    if (!s.carrying[r.index()].valid()) ++free;
  const double big = 1e15;
  const std::size_t columns = free + rows + others;
  // Per object of D with a target: what its bound claims of the way on from there.
  std::vector<double>& claimed = scratch.claimed;
  claimed.clear();
  for (std::size_t k : picked) {
    const ObjectNeed& other = needs[k];
    const RegionId from = s.objectAt[other.object.index()];
    claimed.push_back(other.target.valid()
                          ? std::max(0.0, other.need - pick - drop - move * d(from, other.target))
                          : 0.0);
  }
  std::vector<double>& cost = scratch.cost;
  cost.clear();
  for (std::size_t i : picked) {
    const RegionId at = s.objectAt[needs[i].object.index()];
    for (RobotId r : active)
      if (!s.carrying[r.index()].valid())
        cost.push_back(std::min(big, move * d(s.robotAt[r.index()], at)));
    for (std::size_t c = 0; c < rows; ++c) {
      const RegionId t = needs[picked[c]].target;
      cost.push_back(t.valid() ? std::min(big, std::max(0.0, move * d(t, at) - claimed[c])) : 0.0);
    }
    cost.resize(cost.size() + others, 0.0);
  }
  const double total = cheapestAssignment(cost, rows, columns, scratch);
  return total >= big ? 0.0 : total;
}

}  // namespace lockstep::core::search
