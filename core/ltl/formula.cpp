#include "core/ltl/formula.hpp"

#include <algorithm>
#include <cassert>

namespace lockstep::core::ltl {

bool mutuallyExclusive(const Atom& a, const Atom& b) {
  if (a == b) return false;
  if (a.kind == AtomKind::At && b.kind == AtomKind::At) return true;
  if (a.kind == AtomKind::Carry && b.kind == AtomKind::Carry) return true;
  if (a.kind == AtomKind::In && b.kind == AtomKind::In) return a.object == b.object;
  if (a.kind == AtomKind::In && b.kind == AtomKind::Carry) return a.object == b.object;
  if (a.kind == AtomKind::Carry && b.kind == AtomKind::In) return a.object == b.object;
  return false;
}

std::size_t FormulaStore::KeyHash::operator()(const Key& k) const noexcept {
  std::uint64_t h = 0x9e3779b97f4a7c15ull ^ (static_cast<std::uint64_t>(k.op) << 32) ^ k.atom;
  for (std::uint32_t v : k.kids) h = (h ^ v) * 0x100000001b3ull + (h >> 29);
  return static_cast<std::size_t>(h);
}

std::size_t FormulaStore::AtomHash::operator()(const Atom& a) const noexcept {
  return (static_cast<std::size_t>(a.kind) * 0x9e3779b1u) ^ (a.object.value * 0x85ebca6bu) ^
         (static_cast<std::size_t>(a.region.value) << 20);
}

FormulaStore::FormulaStore() {
  false_ = intern(Op::False, AtomId(), {});
  true_ = intern(Op::True, AtomId(), {});
}

FormulaId FormulaStore::intern(Op op, AtomId atom, std::span<const FormulaId> kids) {
  Key key{op, atom.value, {}};
  key.kids.reserve(kids.size());
  for (FormulaId k : kids) key.kids.push_back(k.value);
  auto it = table_.find(key);
  if (it != table_.end()) return it->second;
  Node n{op, atom, static_cast<std::uint32_t>(kids_.size()),
         static_cast<std::uint32_t>(kids.size())};
  kids_.insert(kids_.end(), kids.begin(), kids.end());
  FormulaId id = FormulaId::fromIndex(nodes_.size());
  nodes_.push_back(n);
  table_.emplace(std::move(key), id);
  return id;
}

AtomId FormulaStore::internAtom(const Atom& a) {
  auto it = atomTable_.find(a);
  if (it != atomTable_.end()) return it->second;
  AtomId id = AtomId::fromIndex(atoms_.size());
  atoms_.push_back(a);
  atomTable_.emplace(a, id);
  return id;
}

FormulaId FormulaStore::atom(const Atom& a) {
  return intern(Op::Atom, internAtom(a), {});
}
FormulaId FormulaStore::notAtom(const Atom& a) {
  return intern(Op::NotAtom, internAtom(a), {});
}

FormulaId FormulaStore::andOf(std::span<const FormulaId> kids) {
  return junction(Op::And, kids);
}
FormulaId FormulaStore::orOf(std::span<const FormulaId> kids) {
  return junction(Op::Or, kids);
}

// And/Or in normal form. For Or, "absorbing" is true and "neutral" false; positive atoms that
// exclude each other make a conjunction false, and negated atoms that exclude each other make a
// disjunction true (!at(a) | !at(b) holds in every state).
FormulaId FormulaStore::junction(Op op, std::span<const FormulaId> kids) {
  const bool isAnd = op == Op::And;
  const FormulaId absorbing = isAnd ? false_ : true_;
  const FormulaId neutral = isAnd ? true_ : false_;
  std::vector<FormulaId> flat;
  flat.reserve(kids.size());
  for (FormulaId k : kids) {
    if (k == absorbing) return absorbing;
    if (k == neutral) continue;
    if (this->op(k) == op) {
      auto sub = this->kids(k);
      flat.insert(flat.end(), sub.begin(), sub.end());
    } else {
      flat.push_back(k);
    }
  }
  std::sort(flat.begin(), flat.end());
  flat.erase(std::unique(flat.begin(), flat.end()), flat.end());
  // Progression builds the same junctions over and over: remember what each operand list gave.
  Key memoKey{op, 0, {}};
  memoKey.kids.reserve(flat.size());
  for (FormulaId k : flat) memoKey.kids.push_back(k.value);
  if (auto it = junctions_.find(memoKey); it != junctions_.end()) return it->second;
  const FormulaId result = normalJunction(op, std::move(flat));
  junctions_.emplace(std::move(memoKey), result);
  return result;
}

// The rest of junction(): `flat` is flattened, sorted and deduplicated.
FormulaId FormulaStore::normalJunction(Op op, std::vector<FormulaId> flat) {
  const bool isAnd = op == Op::And;
  const FormulaId absorbing = isAnd ? false_ : true_;
  const FormulaId neutral = isAnd ? true_ : false_;
  // Complementary literals, and exclusive literals of the polarity that clashes.
  const Op clash = isAnd ? Op::Atom : Op::NotAtom;
  for (std::size_t i = 0; i < flat.size(); ++i) {
    const Op oi = this->op(flat[i]);
    if (oi != Op::Atom && oi != Op::NotAtom) continue;
    for (std::size_t j = i + 1; j < flat.size(); ++j) {
      const Op oj = this->op(flat[j]);
      if (oj != Op::Atom && oj != Op::NotAtom) continue;
      const AtomId ai = atomOf(flat[i]), aj = atomOf(flat[j]);
      if (ai == aj && oi != oj) return absorbing;
      if (oi == clash && oj == clash && mutuallyExclusive(atoms_[ai.index()], atoms_[aj.index()]))
        return absorbing;
    }
  }
  // Context: in a conjunction every operand may assume its siblings true (false in a
  // disjunction), at the same instant, i.e. through nested &/| but not under F or U.
  if (flat.size() > 1) {
    bool changed = false;
    for (std::size_t i = 0; i < flat.size(); ++i) {
      const Op oi = this->op(flat[i]);
      if (oi != Op::And && oi != Op::Or) continue;
      const FormulaId before = flat[i];
      const FormulaId after = assume(before, flat, i, isAnd, 2);
      if (after != before) {
        flat[i] = after;
        changed = true;
      }
    }
    if (changed) return junction(op, flat);
  }
  absorb(op, flat);
  if (flat.empty()) return neutral;
  if (flat.size() == 1) return flat[0];
  return intern(op, AtomId(), flat);
}

// Rebuilds the &/| structure of f (f itself is not replaced) with every occurrence of one of
// `context` (but context[self]) replaced by `value`, `depth` levels deep.
FormulaId FormulaStore::assume(FormulaId f, const std::vector<FormulaId>& context, std::size_t self,
                               bool value, int depth) {
  const Op o = op(f);
  if (depth <= 0 || (o != Op::And && o != Op::Or)) return f;
  std::vector<FormulaId> ks(kids(f).begin(), kids(f).end());
  bool changed = false;
  for (auto& k : ks) {
    for (std::size_t j = 0; j < context.size(); ++j) {
      if (j != self && context[j] == k) {
        k = value ? true_ : false_;
        changed = true;
        break;
      }
    }
    if (k == true_ || k == false_) continue;
    const FormulaId inner = assume(k, context, self, value, depth - 1);
    if (inner != k) {
      k = inner;
      changed = true;
    }
  }
  if (!changed) return f;
  return o == Op::And ? andOf(ks) : orOf(ks);
}

// Cheap implications between operands, applied to a sorted, deduplicated operand list:
//   x | (x & y) = x          x & (x | y) = x
//   x | F x = F x            x & F x = x
//   x | (y U x) = y U x      x & (y U x) = x
// They keep progressed formulas small; each keeps the set of models unchanged.
void FormulaStore::absorb(Op op, std::vector<FormulaId>& kids) const {
  const bool isAnd = op == Op::And;
  const Op dual = isAnd ? Op::Or : Op::And;
  auto has = [&](FormulaId f) { return std::binary_search(kids.begin(), kids.end(), f); };
  std::vector<FormulaId> keep;
  keep.reserve(kids.size());
  for (FormulaId k : kids) {
    bool drop = false;
    const Op o = this->op(k);
    if (o == dual) {
      for (FormulaId sub : this->kids(k)) drop = drop || has(sub);
    } else if (o == Op::Finally || o == Op::Until) {
      // k is implied by its (last) operand: in a conjunction the operand is enough.
      const FormulaId target = this->kids(k).back();
      if (isAnd && has(target)) drop = true;
    }
    if (!drop && !isAnd) {
      // x is implied by F x or y U x, which is also present.
      for (FormulaId other : kids) {
        const Op oo = this->op(other);
        if ((oo == Op::Finally || oo == Op::Until) && this->kids(other).back() == k) {
          drop = true;
          break;
        }
      }
    }
    if (!drop) keep.push_back(k);
  }
  kids.swap(keep);
}

FormulaId FormulaStore::until(FormulaId a, FormulaId b) {
  if (b == true_ || b == false_) return b;
  if (a == false_) return b;
  if (a == true_) return finally(b);
  if (a == b) return a;
  const FormulaId kids[2] = {a, b};
  return intern(Op::Until, AtomId(), kids);
}

FormulaId FormulaStore::finally(FormulaId a) {
  if (a == true_ || a == false_) return a;
  if (op(a) == Op::Finally) return a;
  const FormulaId kids[1] = {a};
  return intern(Op::Finally, AtomId(), kids);
}

FormulaId FormulaStore::release(FormulaId a, FormulaId b) {
  if (b == true_ || b == false_) return b;
  if (a == true_) return b;
  if (a == b) return a;
  const FormulaId kids[2] = {a, b};
  return intern(Op::Release, AtomId(), kids);
}

bool FormulaStore::coSafe(FormulaId f) const {
  if (op(f) == Op::Release) return false;
  for (FormulaId k : kids(f))
    if (!coSafe(k)) return false;
  return true;
}

const std::vector<AtomId>& FormulaStore::atomsOf(FormulaId f) const {
  auto it = atomsOf_.find(f.value);
  if (it != atomsOf_.end()) return it->second;
  std::vector<AtomId> out;
  switch (op(f)) {
    case Op::Atom:
    case Op::NotAtom:
      out.push_back(atomOf(f));
      break;
    case Op::True:
    case Op::False:
      break;
    default:
      for (FormulaId k : kids(f)) {
        const auto& sub = atomsOf(k);
        out.insert(out.end(), sub.begin(), sub.end());
      }
      std::sort(out.begin(), out.end());
      out.erase(std::unique(out.begin(), out.end()), out.end());
  }
  return atomsOf_.emplace(f.value, std::move(out)).first->second;
}

FormulaId FormulaStore::progress(FormulaId f, const std::function<bool(AtomId)>& holds) {
  switch (op(f)) {
    case Op::True:
    case Op::False:
      return f;
    case Op::Atom:
      return holds(atomOf(f)) ? true_ : false_;
    case Op::NotAtom:
      return holds(atomOf(f)) ? false_ : true_;
    case Op::And:
    case Op::Or: {
      const Op o = op(f);
      // Copy: interning below may reallocate kids_.
      std::vector<FormulaId> ks(kids(f).begin(), kids(f).end());
      for (auto& k : ks) k = progress(k, holds);
      return o == Op::And ? andOf(ks) : orOf(ks);
    }
    case Op::Finally: {
      const FormulaId a = kids(f)[0];
      return orOf(progress(a, holds), f);
    }
    case Op::Until: {
      const FormulaId a = kids(f)[0], b = kids(f)[1];
      const FormulaId pb = progress(b, holds);
      const FormulaId pa = progress(a, holds);
      return orOf(pb, andOf(pa, f));
    }
    case Op::Release: {
      const FormulaId a = kids(f)[0], b = kids(f)[1];
      const FormulaId pb = progress(b, holds);
      const FormulaId pa = progress(a, holds);
      return andOf(pb, orOf(pa, f));
    }
  }
  assert(false && "unknown operator");
  return false_;
}

std::string FormulaStore::toString(FormulaId f,
                                   const std::function<std::string(const Atom&)>& name) const {
  auto paren = [&](FormulaId k) {
    const Op o = op(k);
    std::string s = toString(k, name);
    if (o == Op::And || o == Op::Or || o == Op::Until || o == Op::Release) return "(" + s + ")";
    return s;
  };
  switch (op(f)) {
    case Op::True:
      return "true";
    case Op::False:
      return "false";
    case Op::Atom:
      return name(atoms_[atomOf(f).index()]);
    case Op::NotAtom:
      return "!" + name(atoms_[atomOf(f).index()]);
    case Op::And:
    case Op::Or: {
      std::string s;
      for (FormulaId k : kids(f)) {
        if (!s.empty()) s += op(f) == Op::And ? " & " : " | ";
        s += paren(k);
      }
      return s;
    }
    case Op::Until:
      return paren(kids(f)[0]) + " U " + paren(kids(f)[1]);
    case Op::Finally:
      return "F " + paren(kids(f)[0]);
    case Op::Release:
      if (kids(f)[0] == false_) return "G " + paren(kids(f)[1]);
      return paren(kids(f)[0]) + " R " + paren(kids(f)[1]);
  }
  return "?";
}

}  // namespace lockstep::core::ltl
