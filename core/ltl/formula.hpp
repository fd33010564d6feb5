#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/base/ids.hpp"

namespace lockstep::core::ltl {

struct FormulaTag {};
struct AtomTag {};
/// A hash-consed formula of one FormulaStore: equal ids mean structurally equal formulas.
using FormulaId = Id<FormulaTag>;
/// An interned atomic proposition of one FormulaStore.
using AtomId = Id<AtomTag>;

/// The kind of an atomic proposition, evaluated on one robot's own state.
enum class AtomKind : std::uint8_t { At, In, Carry };

/// `at(region)`, `in(object, region)` or `carry(object)`; unused fields are invalid ids.
struct Atom {
  AtomKind kind = AtomKind::At;
  ObjectId object;
  RegionId region;
  bool operator==(const Atom&) const = default;
};

/// True when two distinct atoms can never hold together in one robot state
/// (a robot is in one region, carries at most one object, an object lies in one place).
bool mutuallyExclusive(const Atom& a, const Atom& b);

/// Operators of the normal form: negation only on atoms, no implication.
/// `Release` (a R b: b holds until and including the first a, or forever) makes a formula not
/// co-safe; `G a` is `false R a`.
enum class Op : std::uint8_t { False, True, Atom, NotAtom, And, Or, Until, Finally, Release };

/// Owner of immutable, hash-consed LTL formulas (without next) in negation normal form.
///
/// Every constructor returns the canonical id of its result: `&`/`|` are flattened, sorted by
/// id, deduplicated and constant-folded, `p & !p` is false, two mutually exclusive atoms in a
/// conjunction are false (and dually for `|`), and simple absorptions apply
/// (`x | (x & y) = x`, `x | F x = F x`, `x & (y U x) = x`, ...). Formulas live as long as the
/// store. Not thread-safe, not even for const queries (atomsOf fills a cache).
class FormulaStore {
 public:
  FormulaStore();

  FormulaId trueF() const { return true_; }
  FormulaId falseF() const { return false_; }
  FormulaId atom(const Atom& a);
  FormulaId notAtom(const Atom& a);
  FormulaId andOf(std::span<const FormulaId> kids);
  FormulaId orOf(std::span<const FormulaId> kids);
  FormulaId andOf(FormulaId a, FormulaId b) {
    const FormulaId k[2] = {a, b};
    return andOf(std::span<const FormulaId>(k));
  }
  FormulaId orOf(FormulaId a, FormulaId b) {
    const FormulaId k[2] = {a, b};
    return orOf(std::span<const FormulaId>(k));
  }
  FormulaId until(FormulaId a, FormulaId b);
  FormulaId finally(FormulaId a);
  /// `a R b`; `release(falseF(), b)` is `G b`.
  FormulaId release(FormulaId a, FormulaId b);
  /// True when the formula has no Release: syntactically co-safe.
  [[nodiscard]] bool coSafe(FormulaId f) const;

  [[nodiscard]] Op op(FormulaId f) const { return nodes_[f.index()].op; }
  /// Operands: the conjuncts/disjuncts of And/Or, {a, b} of `a U b` and `a R b`, {a} of `F a`.
  [[nodiscard]] std::span<const FormulaId> kids(FormulaId f) const {
    const Node& n = nodes_[f.index()];
    return {kids_.data() + n.first, n.count};
  }
  /// The atom of an Atom or NotAtom node.
  [[nodiscard]] AtomId atomOf(FormulaId f) const { return nodes_[f.index()].atom; }
  [[nodiscard]] const Atom& atomInfo(AtomId a) const { return atoms_[a.index()]; }
  [[nodiscard]] std::size_t atomCount() const { return atoms_.size(); }
  [[nodiscard]] std::size_t size() const { return nodes_.size(); }
  /// The id an atom would have (interning it if new).
  AtomId internAtom(const Atom& a);

  /// Atoms the formula mentions, sorted by id, computed once per formula (a cache that reading
  /// fills; references stay valid as long as the store).
  const std::vector<AtomId>& atomsOf(FormulaId f) const;

  /// One progression step: the formula that the rest of the word must satisfy after a letter
  /// in which exactly the atoms with `holds(atom) == true` are true.
  /// `F a -> a' | F a`, `a U b -> b' | (a' & (a U b))`, `a R b -> b' & (a' | (a R b))`.
  FormulaId progress(FormulaId f, const std::function<bool(AtomId)>& holds);

  /// Text in the contract's syntax; `name(atom)` prints an atom.
  std::string toString(FormulaId f, const std::function<std::string(const Atom&)>& name) const;

 private:
  struct Node {
    Op op;
    AtomId atom;
    std::uint32_t first = 0;
    std::uint32_t count = 0;
  };
  struct Key {
    Op op;
    std::uint32_t atom;
    std::vector<std::uint32_t> kids;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const noexcept;
  };
  struct AtomHash {
    std::size_t operator()(const Atom& a) const noexcept;
  };

  FormulaId intern(Op op, AtomId atom, std::span<const FormulaId> kids);
  FormulaId junction(Op op, std::span<const FormulaId> kids);
  FormulaId normalJunction(Op op, std::vector<FormulaId> flat);
  void absorb(Op op, std::vector<FormulaId>& kids) const;
  FormulaId assume(FormulaId f, const std::vector<FormulaId>& context, std::size_t self, bool value,
                   int depth);

  std::vector<Node> nodes_;
  std::vector<FormulaId> kids_;
  std::unordered_map<Key, FormulaId, KeyHash> table_;
  std::unordered_map<Key, FormulaId, KeyHash> junctions_;  // sorted operand list -> result
  std::vector<Atom> atoms_;
  std::unordered_map<Atom, AtomId, AtomHash> atomTable_;
  mutable std::unordered_map<std::uint32_t, std::vector<AtomId>> atomsOf_;  // filled by atomsOf
  FormulaId false_, true_;
};

}  // namespace lockstep::core::ltl
