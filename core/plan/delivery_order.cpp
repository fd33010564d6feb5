#include "core/plan/delivery_order.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace lockstep::core::plan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-9;  // an improvement smaller than this is rounding

// The visit of one conjunct, if it is `F in(o, r)` or `F at(r)`.
std::optional<Visit> visitOf(const ltl::FormulaStore& store, ltl::FormulaId f) {
  if (store.op(f) != ltl::Op::Finally) return std::nullopt;
  const ltl::FormulaId g = store.kids(f)[0];
  if (store.op(g) != ltl::Op::Atom) return std::nullopt;
  const ltl::Atom& a = store.atomInfo(store.atomOf(g));
  if (a.kind == ltl::AtomKind::In) return Visit{a.object, a.region};
  if (a.kind == ltl::AtomKind::At) return Visit{ObjectId(), a.region};
  return std::nullopt;
}

// The tour of the local search: position 0 is the robot's start, positions 1..n the visits
// (node j + 1 is visit j); after the last visit the path ends, which the closing edge back to
// the start (cost 0) expresses. The first `fixed` positions never move.
class Tour {
 public:
  Tour(const VisitCosts& c, std::vector<std::size_t> nodes, std::size_t fixed)
      : c_(c), t_(std::move(nodes)), fixed_(fixed) {}

  // Cost of going from node a to node b (node 0: the start).
  [[nodiscard]] double edge(std::size_t a, std::size_t b) const {
    if (b == 0) return 0.0;
    return a == 0 ? c_.first(b - 1) : c_.link(a - 1, b - 1);
  }
  [[nodiscard]] std::size_t at(std::size_t k) const { return k < t_.size() ? t_[k] : 0; }

  // 2-opt: reverses the first improving segment [i, j]; false when none improves.
  bool twoOpt() {
    const std::size_t n = t_.size();
    std::vector<double> fwd(n, 0.0), bwd(n, 0.0);  // sums over the edges k -> k+1, k < n-1
    for (std::size_t k = 0; k + 1 < n; ++k) {
      fwd[k + 1] = fwd[k] + edge(t_[k], t_[k + 1]);
      bwd[k + 1] = bwd[k] + edge(t_[k + 1], t_[k]);
    }
    for (std::size_t i = std::max<std::size_t>(fixed_, 1); i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        const double before = edge(at(i - 1), at(i)) + edge(at(j), at(j + 1)) + (fwd[j] - fwd[i]);
        const double after = edge(at(i - 1), at(j)) + edge(at(i), at(j + 1)) + (bwd[j] - bwd[i]);
        if (after < before - kEps) {
          std::reverse(t_.begin() + static_cast<std::ptrdiff_t>(i),
                       t_.begin() + static_cast<std::ptrdiff_t>(j + 1));
          return true;
        }
      }
    return false;
  }

  // Or-opt: moves the first improving run of 1-3 visits elsewhere (same direction).
  bool orOpt() {
    const std::size_t n = t_.size();
    for (std::size_t len = 1; len <= 3; ++len)
      for (std::size_t i = std::max<std::size_t>(fixed_, 1); i + len <= n; ++i) {
        const std::size_t a = at(i - 1), s = at(i), e = at(i + len - 1), b = at(i + len);
        const double gain = edge(a, s) + edge(e, b) - edge(a, b);
        for (std::size_t p = std::max<std::size_t>(fixed_, 1) - 1; p < n; ++p) {
          if (p + 1 >= i && p < i + len) continue;  // inside or next to the run
          const std::size_t x = at(p), y = at(p + 1);
          if (edge(x, s) + edge(e, y) - edge(x, y) < gain - kEps) {
            move(i, len, p);
            return true;
          }
        }
      }
    return false;
  }

  [[nodiscard]] std::vector<std::size_t> order() const {
    std::vector<std::size_t> out;
    for (std::size_t k = 1; k < t_.size(); ++k) out.push_back(t_[k] - 1);
    return out;
  }

 private:
  // Moves positions [i, i+len) to just after position p (p outside the run).
  void move(std::size_t i, std::size_t len, std::size_t p) {
    std::vector<std::size_t> run(t_.begin() + static_cast<std::ptrdiff_t>(i),
                                 t_.begin() + static_cast<std::ptrdiff_t>(i + len));
    std::vector<std::size_t> rest;
    for (std::size_t k = 0; k < t_.size(); ++k)
      if (k < i || k >= i + len) rest.push_back(t_[k]);
    const std::size_t where = p < i ? p + 1 : p + 1 - len;
    rest.insert(rest.begin() + static_cast<std::ptrdiff_t>(where), run.begin(), run.end());
    t_ = std::move(rest);
  }

  const VisitCosts& c_;
  std::vector<std::size_t> t_;
  std::size_t fixed_;
};

}  // namespace

std::optional<std::vector<Visit>> batchVisits(const ltl::FormulaStore& store, ltl::FormulaId f) {
  std::vector<Visit> visits;
  if (auto v = visitOf(store, f)) {
    visits.push_back(*v);
  } else if (store.op(f) == ltl::Op::And) {
    for (ltl::FormulaId k : store.kids(f)) {
      auto kid = visitOf(store, k);
      if (!kid) return std::nullopt;
      visits.push_back(*kid);
    }
  } else {
    return std::nullopt;
  }
  for (std::size_t i = 0; i < visits.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (visits[i].object.valid() && visits[i].object == visits[j].object) return std::nullopt;
  return visits;
}

VisitCosts::VisitCosts(const std::vector<Visit>& visits, const Costs& w, RegionId robotAt,
                       ObjectId carrying, const std::vector<RegionId>& objectAt,
                       DistanceCache& distances)
    : forced_(visits.size()) {
  auto d = [&](RegionId x, RegionId y) {
    if (!x.valid() || !y.valid()) return kInf;
    const std::uint32_t v = distances.distance(x, y);
    return v == Workspace::kUnreachable ? kInf : static_cast<double>(v);
  };
  const std::size_t n = visits.size();
  std::vector<RegionId> begin(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Visit& v = visits[i];
    if (!v.object.valid()) {
      begin[i] = v.region;
      inner_.push_back(0.0);
    } else if (v.object == carrying) {
      forced_ = i;
      begin[i] = robotAt;
      inner_.push_back(d(robotAt, v.region) * w.move + w.drop);
    } else {
      begin[i] = objectAt[v.object.index()];
      inner_.push_back(d(begin[i], v.region) * w.move + w.pick + w.drop);
    }
  }
  for (std::size_t j = 0; j < n; ++j) first_.push_back(d(robotAt, begin[j]) * w.move);
  link_.assign(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      link_[i * n + j] = i == j ? kInf : d(visits[i].region, begin[j]) * w.move;
}

double VisitCosts::cost(const std::vector<std::size_t>& order) const {
  double c = 0.0;
  for (std::size_t k = 0; k < order.size(); ++k)
    c += (k == 0 ? first(order[k]) : link(order[k - 1], order[k])) + inner(order[k]);
  return c;
}

std::vector<std::size_t> heuristicOrder(const VisitCosts& c) {
  const std::size_t n = c.size();
  if (n == 0) return {};
  std::vector<std::size_t> nodes{0};
  std::vector<std::uint8_t> placed(n, 0);
  std::size_t fixed = 1;
  if (c.forcedFirst() < n) {
    nodes.push_back(c.forcedFirst() + 1);
    placed[c.forcedFirst()] = 1;
    fixed = 2;
  }
  Tour probe(c, {}, 0);  // edge costs only
  // Cheapest insertion: the visit whose best insertion adds least goes there.
  while (nodes.size() < n + 1) {
    double best = kInf;
    std::size_t bestVisit = n, bestPos = 0;
    for (std::size_t v = 0; v < n; ++v) {
      if (placed[v]) continue;
      for (std::size_t p = fixed - 1; p < nodes.size(); ++p) {
        const std::size_t a = nodes[p], b = p + 1 < nodes.size() ? nodes[p + 1] : 0;
        const double add = probe.edge(a, v + 1) + probe.edge(v + 1, b) - probe.edge(a, b);
        if (add < best - kEps || bestVisit == n) {
          best = add;
          bestVisit = v;
          bestPos = p + 1;
        }
      }
    }
    placed[bestVisit] = 1;
    nodes.insert(nodes.begin() + static_cast<std::ptrdiff_t>(bestPos), bestVisit + 1);
  }
  Tour tour(c, std::move(nodes), fixed);
  if (std::isinf(c.cost(tour.order()))) return tour.order();  // some visit is unreachable
  // Each improvement lowers the cost by more than kEps, so this ends; the bound only caps
  // the time of pathological inputs.
  for (std::size_t round = 0; round < 100 * n * n; ++round)
    if (!tour.twoOpt() && !tour.orOpt()) break;
  return tour.order();
}

std::vector<std::size_t> exactOrder(const VisitCosts& c) {
  const std::size_t n = c.size();
  assert(n <= kMaxExactVisits && "Held-Karp is exponential");
  if (n == 0) return {};
  const std::size_t full = (std::size_t{1} << n) - 1;
  // best[mask * n + last]: cheapest path from the start through the visits of mask, ending
  // with `last` (the inner costs are the same for every order and left out).
  std::vector<double> best((full + 1) * n, kInf);
  std::vector<std::uint8_t> prev((full + 1) * n, 0);
  for (std::size_t j = 0; j < n; ++j)
    if (c.forcedFirst() >= n || c.forcedFirst() == j)
      best[(std::size_t{1} << j) * n + j] = c.first(j);
  for (std::size_t mask = 1; mask <= full; ++mask)
    for (std::size_t last = 0; last < n; ++last) {
      const double here = best[mask * n + last];
      if (!(mask >> last & 1) || std::isinf(here)) continue;
      for (std::size_t j = 0; j < n; ++j) {
        if (mask >> j & 1) continue;
        const std::size_t next = (mask | std::size_t{1} << j) * n + j;
        const double g = here + c.link(last, j);
        if (g < best[next] - kEps) {
          best[next] = g;
          prev[next] = static_cast<std::uint8_t>(last);
        }
      }
    }
  std::size_t last = 0;
  for (std::size_t j = 1; j < n; ++j)
    if (best[full * n + j] < best[full * n + last] - kEps) last = j;
  std::vector<std::size_t> order;
  for (std::size_t mask = full;;) {
    order.push_back(last);
    const std::size_t before = mask & ~(std::size_t{1} << last);
    if (before == 0) break;
    last = prev[mask * n + last];
    mask = before;
  }
  std::reverse(order.begin(), order.end());
  return order;
}

}  // namespace lockstep::core::plan
