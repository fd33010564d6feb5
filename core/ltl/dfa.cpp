#include "core/ltl/dfa.hpp"

#include <algorithm>
#include <cassert>
#include <optional>

namespace lockstep::core::ltl {

Dfa::Dfa(FormulaStore& store, FormulaId spec) : Dfa(store, spec, Limits{}) {}

Dfa::Dfa(FormulaStore& store, FormulaId spec, Limits limits) : store_(&store) {
  atoms_ = store.atomsOf(spec);
  assert(atoms_.size() <= kMaxAtoms);
  stateOf(spec);
  enumerateLetters(limits.maxLetters);
  if (!letters_.empty()) explore(limits);
}

Dfa::State Dfa::stateOf(FormulaId f) {
  auto [it, inserted] = byFormula_.emplace(f.value, static_cast<State>(formulas_.size()));
  if (!inserted) return it->second;
  formulas_.push_back(f);
  std::uint64_t mask = 0;
  for (AtomId a : store_->atomsOf(f)) {
    auto pos = std::lower_bound(atoms_.begin(), atoms_.end(), a);
    mask |= std::uint64_t{1} << (pos - atoms_.begin());
  }
  relevant_.push_back(mask);
  dead_.push_back(f == store_->falseF() ? 1 : 0);
  return it->second;
}

Dfa::State Dfa::step(State s, std::uint64_t letter) {
  const Key key{s, letter & relevant_[s]};
  auto it = transitions_.find(key);
  if (it != transitions_.end()) return it->second;
  const FormulaId f = formulas_[s];
  const FormulaId next = store_->progress(f, [&](AtomId a) {
    auto pos = std::lower_bound(atoms_.begin(), atoms_.end(), a);
    return ((key.letter >> (pos - atoms_.begin())) & 1u) != 0;
  });
  const State t = stateOf(next);
  transitions_.emplace(key, t);
  return t;
}

// Consistent letters: at most one `at`, at most one `carry`, each object in at most one region
// and not in a region while carried.
void Dfa::enumerateLetters(std::size_t cap) {
  std::vector<int> atBits, carryBits;
  std::vector<std::pair<ObjectId, std::vector<int>>> inBits;
  for (std::size_t i = 0; i < atoms_.size(); ++i) {
    const Atom& a = store_->atomInfo(atoms_[i]);
    const int bit = static_cast<int>(i);
    if (a.kind == AtomKind::At) {
      atBits.push_back(bit);
    } else if (a.kind == AtomKind::Carry) {
      carryBits.push_back(bit);
    } else {
      auto it =
          std::find_if(inBits.begin(), inBits.end(), [&](auto& p) { return p.first == a.object; });
      if (it == inBits.end())
        inBits.push_back({a.object, {bit}});
      else
        it->second.push_back(bit);
    }
  }
  double count = static_cast<double>(atBits.size() + 1) * static_cast<double>(carryBits.size() + 1);
  for (auto& p : inBits) count *= static_cast<double>(p.second.size() + 1);
  if (count > static_cast<double>(cap)) return;

  std::vector<std::uint64_t> out;
  auto carriedObject = [&](std::uint64_t letter) -> std::optional<ObjectId> {
    for (int b : carryBits)
      if ((letter >> b) & 1u) return store_->atomInfo(atoms_[static_cast<std::size_t>(b)]).object;
    return std::nullopt;
  };
  std::vector<std::uint64_t> partial;
  for (int a = -1; a < static_cast<int>(atBits.size()); ++a) {
    for (int c = -1; c < static_cast<int>(carryBits.size()); ++c) {
      std::uint64_t base = 0;
      if (a >= 0) base |= std::uint64_t{1} << atBits[static_cast<std::size_t>(a)];
      if (c >= 0) base |= std::uint64_t{1} << carryBits[static_cast<std::size_t>(c)];
      partial.assign(1, base);
      const auto carried = carriedObject(base);
      for (auto& [object, bits] : inBits) {
        const std::size_t n = partial.size();
        if (carried && *carried == object) continue;  // a carried object lies nowhere
        for (int b : bits)
          for (std::size_t k = 0; k < n; ++k)
            partial.push_back(partial[k] | (std::uint64_t{1} << b));
      }
      out.insert(out.end(), partial.begin(), partial.end());
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  letters_ = std::move(out);
}

void Dfa::explore(const Limits& limits) {
  std::vector<std::vector<State>> preds;
  for (State s = 0; s < formulas_.size(); ++s) {
    // Too big: stay lazy; then only `false` is known to be dead.
    if (formulas_.size() > limits.maxStates ||
        formulas_.size() * letters_.size() > limits.maxTransitions)
      return;
    for (std::uint64_t letter : letters_) {
      const State t = step(s, letter);
      if (preds.size() < formulas_.size()) preds.resize(formulas_.size());
      preds[t].push_back(s);
    }
  }
  preds.resize(formulas_.size());
  // Backward reachability from the accepting state.
  std::vector<std::uint8_t> live(formulas_.size(), 0);
  std::vector<State> stack;
  for (State s = 0; s < formulas_.size(); ++s) {
    if (accepting(s)) {
      live[s] = 1;
      stack.push_back(s);
    }
  }
  while (!stack.empty()) {
    const State t = stack.back();
    stack.pop_back();
    for (State s : preds[t]) {
      if (!live[s]) {
        live[s] = 1;
        stack.push_back(s);
      }
    }
  }
  for (State s = 0; s < formulas_.size(); ++s) dead_[s] = live[s] ? 0 : 1;
  complete_ = true;
}

}  // namespace lockstep::core::ltl
