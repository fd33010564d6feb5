#include "core/model/problem.hpp"

#include <algorithm>
#include <limits>

namespace lockstep::core {

std::optional<RobotId> Problem::findRobot(std::string_view n) const {
  for (std::size_t i = 0; i < robots.size(); ++i)
    if (robots[i].name == n) return RobotId::fromIndex(i);
  return std::nullopt;
}

std::optional<ObjectId> Problem::findObject(std::string_view n) const {
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (objects[i].name == n) return ObjectId::fromIndex(i);
  return std::nullopt;
}

std::string Problem::atomText(const ltl::Atom& a) const {
  switch (a.kind) {
    case ltl::AtomKind::At:
      return "at(" + workspace.regionName(a.region) + ")";
    case ltl::AtomKind::In:
      return "in(" + objects[a.object.index()].name + ", " + workspace.regionName(a.region) + ")";
    case ltl::AtomKind::Carry:
      return "carry(" + objects[a.object.index()].name + ")";
  }
  return "?";
}

std::string Problem::formulaText(const ltl::FormulaStore& store, ltl::FormulaId f) const {
  return store.toString(f, [this](const ltl::Atom& a) { return atomText(a); });
}

const char* faultName(Fault::Kind k) {
  switch (k) {
    case Fault::Kind::Stall:
      return "stall";
    case Fault::Kind::Slip:
      return "slip";
    case Fault::Kind::Push:
      return "push";
  }
  return "?";
}

Problem withNoticed(Problem p, const std::vector<Disturbance>& noticed) {
  for (const Disturbance& d : noticed) {
    const auto at =
        std::upper_bound(p.disturbances.begin(), p.disturbances.end(), d.after,
                         [](std::size_t after, const Disturbance& x) { return after < x.after; });
    p.disturbances.insert(at, d);
  }
  return p;
}

Costs Problem::cheapestCosts(const std::vector<RobotId>& team) const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Costs c{inf, inf, inf};
  for (RobotId r : team) {
    const Costs& w = robot(r).costs;
    c.move = std::min(c.move, w.move);
    c.pick = std::min(c.pick, w.pick);
    c.drop = std::min(c.drop, w.drop);
  }
  return c;
}

}  // namespace lockstep::core
