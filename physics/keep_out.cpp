#include "physics/keep_out.hpp"

#include <algorithm>

namespace lockstep::physics {

using core::ltl::Buchi;

KeepOutGuard::KeepOutGuard(const core::Problem& problem, const core::TeamState& start)
    : p_(problem), store_(problem.formulas) {
  for (std::size_t r = 0; r < p_.robots.size(); ++r) {
    const core::ltl::FormulaId spec = p_.robots[r].spec;
    if (store_.coSafe(spec)) continue;
    followed_.push_back({core::RobotId::fromIndex(r), Buchi(store_, spec), {Buchi::kInitial}});
  }
  advance(start);
}

std::uint64_t KeepOutGuard::letter(const Followed& f, const core::TeamState& s) const {
  std::uint64_t l = 0;
  const auto atoms = f.buchi.atoms();
  for (std::size_t i = 0; i < atoms.size(); ++i)
    if (core::holds(store_.atomInfo(atoms[i]), f.robot, s)) l |= std::uint64_t{1} << i;
  return l;
}

std::vector<Buchi::State> KeepOutGuard::step(Followed& f, const std::vector<Buchi::State>& from,
                                             const core::TeamState& s) {
  const std::uint64_t l = letter(f, s);
  std::vector<Buchi::State> next;
  for (Buchi::State q : from)
    for (const Buchi::Edge& e : f.buchi.step(q, l)) next.push_back(e.to);
  std::sort(next.begin(), next.end());
  next.erase(std::unique(next.begin(), next.end()), next.end());
  return next;
}

void KeepOutGuard::advance(const core::TeamState& now) {
  for (Followed& f : followed_) f.states = step(f, f.states, now);
}

bool KeepOutGuard::allows(const core::TeamState& now, core::RobotId r, core::RegionId to) {
  if (followed_.empty()) return true;
  core::TeamState there = now;
  const core::Event move{r, core::ActionKind::Move, now.robotAt[r.index()], to, core::ObjectId()};
  if (core::applyEvent(p_, there, move)) return false;
  for (Followed& f : followed_) {
    if (f.states.empty()) continue;  // already broken: nothing a detour could save
    const std::vector<Buchi::State> away = step(f, f.states, there);
    if (away.empty() || step(f, away, now).empty()) return false;
  }
  return true;
}

bool KeepOutGuard::broken(core::RobotId r) const {
  for (const Followed& f : followed_)
    if (f.robot == r) return f.states.empty();
  return false;
}

}  // namespace lockstep::physics
