#include "render/keep_out_regions.hpp"

#include <algorithm>
#include <functional>

namespace lockstep::render {
namespace {

using core::ltl::AtomId;
using core::ltl::FormulaId;
using core::ltl::FormulaStore;
using core::ltl::Op;

bool propositional(const FormulaStore& s, FormulaId f) {
  switch (s.op(f)) {
    case Op::True:
    case Op::False:
    case Op::Atom:
    case Op::NotAtom:
      return true;
    case Op::And:
    case Op::Or:
      return std::all_of(s.kids(f).begin(), s.kids(f).end(),
                         [&](FormulaId k) { return propositional(s, k); });
    default:
      return false;
  }
}

bool eval(const FormulaStore& s, FormulaId f, const std::function<bool(AtomId)>& holds) {
  switch (s.op(f)) {
    case Op::True:
      return true;
    case Op::Atom:
      return holds(s.atomOf(f));
    case Op::NotAtom:
      return !holds(s.atomOf(f));
    case Op::And:
      return std::all_of(s.kids(f).begin(), s.kids(f).end(),
                         [&](FormulaId k) { return eval(s, k, holds); });
    case Op::Or:
      return std::any_of(s.kids(f).begin(), s.kids(f).end(),
                         [&](FormulaId k) { return eval(s, k, holds); });
    default:
      return false;
  }
}

// The invariants psi of the top-level conjuncts `G psi` (false R psi) of `f`.
void invariants(const FormulaStore& s, FormulaId f, std::vector<FormulaId>& out) {
  if (s.op(f) == Op::And) {
    for (FormulaId k : s.kids(f)) invariants(s, k, out);
  } else if (s.op(f) == Op::Release && s.op(s.kids(f)[0]) == Op::False &&
             propositional(s, s.kids(f)[1])) {
    out.push_back(s.kids(f)[1]);
  }
}

// Marks the regions invariant `psi` keeps its robot out of.
void markInvariant(const core::Problem& p, FormulaId psi, std::vector<std::uint8_t>& keepOut) {
  const FormulaStore& s = p.formulas;
  std::vector<AtomId> others;
  std::vector<core::RegionId> named;  // regions of at() atoms
  for (AtomId a : s.atomsOf(psi)) {
    const core::ltl::Atom& atom = s.atomInfo(a);
    if (atom.kind == core::ltl::AtomKind::At)
      named.push_back(atom.region);
    else
      others.push_back(a);
  }
  if (others.size() > 10) return;
  const std::size_t regions = p.workspace.regionCount();
  for (std::uint32_t bits = 0; bits < (1u << others.size()); ++bits) {
    // Whether psi holds with the robot in `at` (invalid: a region psi does not name).
    auto holdsIn = [&](core::RegionId at) {
      return eval(s, psi, [&](AtomId a) {
        const core::ltl::Atom& atom = s.atomInfo(a);
        if (atom.kind == core::ltl::AtomKind::At) return atom.region == at;
        const auto k = std::find(others.begin(), others.end(), a) - others.begin();
        return ((bits >> k) & 1u) != 0;
      });
    };
    std::vector<std::uint8_t> fine(named.size());
    bool anyFine = false;
    for (std::size_t i = 0; i < named.size(); ++i) anyFine |= (fine[i] = holdsIn(named[i])) != 0;
    const bool elsewhereFine = named.size() < regions && holdsIn(core::RegionId());
    if (!anyFine && !elsewhereFine) continue;  // no robot state has these other atoms
    for (std::size_t i = 0; i < named.size(); ++i)
      if (!fine[i]) keepOut[named[i].index()] = 1;
    if (!elsewhereFine)
      for (std::size_t c = 0; c < regions; ++c)
        if (std::find(named.begin(), named.end(), core::RegionId::fromIndex(c)) == named.end())
          keepOut[c] = 1;
  }
}

}  // namespace

std::vector<std::vector<std::size_t>> keepOutRegions(const core::Problem& p) {
  const std::size_t regions = p.workspace.regionCount();
  std::vector<std::vector<std::size_t>> out(regions);
  for (std::size_t r = 0; r < p.robots.size(); ++r) {
    std::vector<FormulaId> psis;
    invariants(p.formulas, p.robots[r].spec, psis);
    if (psis.empty()) continue;
    std::vector<std::uint8_t> keepOut(regions, 0);
    for (FormulaId psi : psis) markInvariant(p, psi, keepOut);
    for (std::size_t c = 0; c < regions; ++c)
      if (keepOut[c] && !p.workspace.blocked(core::RegionId::fromIndex(c))) out[c].push_back(r);
  }
  return out;
}

}  // namespace lockstep::render
