#include "core/ltl/buchi.hpp"

#include <algorithm>
#include <cassert>
#include <iterator>

namespace lockstep::core::ltl {

Buchi::Buchi(FormulaStore& store, FormulaId spec) : store_(&store) {
  const auto& as = store.atomsOf(spec);
  atoms_.assign(as.begin(), as.end());
  assert(atoms_.size() <= 64);
  numberMarks(spec);
  assert(marked_.size() <= kMaxMarks);
  if (spec == store.trueF())
    stateOf({});
  else
    stateOf({spec});
}

namespace {

// Calls `visit` once on every distinct subformula of f, depth first, left operands first: the
// same order for the same formula.
template <class Visit>
void eachSubformula(const FormulaStore& store, FormulaId f, Visit visit) {
  std::vector<bool> visited(store.size(), false);
  std::vector<FormulaId> stack{f};
  while (!stack.empty()) {
    const FormulaId g = stack.back();
    stack.pop_back();
    if (visited[g.index()]) continue;
    visited[g.index()] = true;
    visit(g);
    const auto kids = store.kids(g);
    for (std::size_t i = kids.size(); i-- > 0;) stack.push_back(kids[i]);
  }
}

bool ownsMark(const FormulaStore& store, FormulaId f) {
  return store.op(f) == Op::Until || store.op(f) == Op::Finally;
}

}  // namespace

std::size_t Buchi::markCountOf(const FormulaStore& store, FormulaId spec) {
  std::size_t marks = 0;
  eachSubformula(store, spec, [&](FormulaId g) { marks += ownsMark(store, g) ? 1 : 0; });
  return marks;
}

void Buchi::numberMarks(FormulaId f) {
  eachSubformula(*store_, f, [&](FormulaId g) {
    if (!ownsMark(*store_, g)) return;
    bit_.emplace(g.value, marked_.size());
    marked_.push_back(g);
  });
}

Buchi::State Buchi::stateOf(std::vector<FormulaId> obligations) {
  auto it = byObligations_.find(obligations);
  if (it != byObligations_.end()) return it->second;
  const auto s = static_cast<State>(states_.size());
  byObligations_.emplace(obligations, s);
  states_.push_back(std::move(obligations));
  return s;
}

bool Buchi::holds(AtomId a, std::uint64_t letter) const {
  const auto it = std::lower_bound(atoms_.begin(), atoms_.end(), a);
  assert(it != atoms_.end() && *it == a);
  return ((letter >> static_cast<unsigned>(it - atoms_.begin())) & 1u) != 0;
}

// Keeps an antichain: a branch with the same obligations as another and a superset of its
// postponements accepts no more words, so it goes. Sorted, hence deterministic.
void Buchi::prune(Branches& b) {
  std::sort(b.begin(), b.end(), [](const Branch& x, const Branch& y) {
    if (x.next != y.next) return x.next < y.next;
    return x.postponed < y.postponed;
  });
  Branches keep;
  for (Branch& x : b) {
    bool dominated = false;
    for (const Branch& k : keep)
      if (k.next == x.next && (k.postponed & ~x.postponed) == 0) dominated = true;
    if (!dominated) keep.push_back(std::move(x));
  }
  b.swap(keep);
}

Buchi::Branches Buchi::product(const Branches& x, const Branches& y) {
  Branches out;
  for (const Branch& a : x) {
    for (const Branch& b : y) {
      Branch c;
      std::set_union(a.next.begin(), a.next.end(), b.next.begin(), b.next.end(),
                     std::back_inserter(c.next));
      c.postponed = a.postponed | b.postponed;
      out.push_back(std::move(c));
    }
  }
  prune(out);
  return out;
}

// The ways f can hold on a word whose first letter is `letter`:
//   a U b = b | (a & X(a U b)) (postponing u),  F a = a | X F a (postponing),
//   a R b = b & (a | X(a R b)).
Buchi::Branches Buchi::expand(FormulaId f, std::uint64_t letter) {
  const Branches yes{Branch{}};
  switch (store_->op(f)) {
    case Op::True:
      return yes;
    case Op::False:
      return {};
    case Op::Atom:
      return holds(store_->atomOf(f), letter) ? yes : Branches{};
    case Op::NotAtom:
      return holds(store_->atomOf(f), letter) ? Branches{} : yes;
    case Op::And: {
      Branches acc = yes;
      const std::vector<FormulaId> ks(store_->kids(f).begin(), store_->kids(f).end());
      for (FormulaId k : ks) {
        if (acc.empty()) break;
        acc = product(acc, expand(k, letter));
      }
      return acc;
    }
    case Op::Or: {
      Branches acc;
      const std::vector<FormulaId> ks(store_->kids(f).begin(), store_->kids(f).end());
      for (FormulaId k : ks) {
        Branches b = expand(k, letter);
        acc.insert(acc.end(), std::make_move_iterator(b.begin()), std::make_move_iterator(b.end()));
      }
      prune(acc);
      return acc;
    }
    case Op::Until:
    case Op::Finally: {
      const bool until = store_->op(f) == Op::Until;
      const FormulaId target = store_->kids(f).back();
      Branches acc = expand(target, letter);
      const Branches later{Branch{{f}, 1ull << bit_.at(f.value)}};
      Branches wait = until ? product(expand(store_->kids(f)[0], letter), later) : later;
      acc.insert(acc.end(), wait.begin(), wait.end());
      prune(acc);
      return acc;
    }
    case Op::Release: {
      const FormulaId a = store_->kids(f)[0], b = store_->kids(f)[1];
      Branches either = expand(a, letter);
      either.push_back(Branch{{f}, 0});
      prune(either);
      return product(expand(b, letter), either);
    }
  }
  assert(false && "unknown operator");
  return {};
}

const std::vector<Buchi::Edge>& Buchi::step(State s, std::uint64_t letter) {
  const std::uint64_t mask = atoms_.size() == 64 ? ~0ull : (1ull << atoms_.size()) - 1;
  letter &= mask;
  const auto key = std::make_pair(s, letter);
  if (auto it = edges_.find(key); it != edges_.end()) return it->second;
  Branches acc{Branch{}};
  const std::vector<FormulaId> obligations = states_[s];  // copy: stateOf may reallocate
  for (FormulaId f : obligations) {
    if (acc.empty()) break;
    acc = product(acc, expand(f, letter));
  }
  std::vector<Edge> out;
  for (Branch& b : acc) out.push_back({stateOf(std::move(b.next)), allMarks() & ~b.postponed});
  std::sort(out.begin(), out.end(), [](const Edge& x, const Edge& y) {
    return x.to != y.to ? x.to < y.to : x.marks < y.marks;
  });
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return edges_.emplace(key, std::move(out)).first->second;
}

}  // namespace lockstep::core::ltl
