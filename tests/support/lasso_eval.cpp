#include "tests/support/lasso_eval.hpp"

#include <cassert>
#include <vector>

namespace lockstep::testing {
namespace {

using core::ltl::SyntaxOp;
using core::ltl::SyntaxTree;
using Truth = std::vector<bool>;

class LassoEval {
 public:
  LassoEval(const SyntaxTree& tree, std::size_t prefix, std::size_t cycle, const AtomOracle& atom)
      : tree_(tree), prefix_(prefix), n_(prefix + cycle), atom_(atom) {}

  Truth eval(int node) {
    const auto& nd = tree_.node(node);
    Truth v(n_, false);
    switch (nd.op) {
      case SyntaxOp::True:
        return Truth(n_, true);
      case SyntaxOp::False:
        return v;
      case SyntaxOp::At:
      case SyntaxOp::In:
      case SyntaxOp::Carry:
        for (std::size_t i = 0; i < n_; ++i) v[i] = atom_(nd, i);
        return v;
      case SyntaxOp::Not: {
        const Truth a = eval(nd.left);
        for (std::size_t i = 0; i < n_; ++i) v[i] = !a[i];
        return v;
      }
      case SyntaxOp::And:
      case SyntaxOp::Or:
      case SyntaxOp::Implies: {
        const Truth a = eval(nd.left), b = eval(nd.right);
        for (std::size_t i = 0; i < n_; ++i)
          v[i] = nd.op == SyntaxOp::And ? (a[i] && b[i])
                 : nd.op == SyntaxOp::Or ? (a[i] || b[i])
                                         : (!a[i] || b[i]);
        return v;
      }
      case SyntaxOp::Until:
        return fixpoint(eval(nd.left), eval(nd.right), false);
      case SyntaxOp::Finally:
        return fixpoint(Truth(n_, true), eval(nd.left), false);
      case SyntaxOp::Globally:  // G a: a holds now and G a holds next (greatest)
        return fixpoint(eval(nd.left), Truth(n_, false), true);
      case SyntaxOp::WeakUntil:
        return fixpoint(eval(nd.left), eval(nd.right), true);
      case SyntaxOp::Release: {
        // a R b = b W (a & b)
        const Truth a = eval(nd.left), b = eval(nd.right);
        Truth ab(n_);
        for (std::size_t i = 0; i < n_; ++i) ab[i] = a[i] && b[i];
        return fixpoint(b, ab, true);
      }
      case SyntaxOp::Next:
        break;
    }
    assert(false && "X has no lasso semantics here");
    return v;
  }

 private:
  [[nodiscard]] std::size_t next(std::size_t i) const { return i + 1 < n_ ? i + 1 : prefix_; }

  // x(i) = b(i) | (a(i) & x(next(i))): the least solution is a U b, the greatest a W b.
  // Iterating n times from false (true) reaches the least (greatest) fixpoint.
  Truth fixpoint(const Truth& a, const Truth& b, bool greatest) const {
    Truth x(n_, greatest);
    for (std::size_t round = 0; round <= n_; ++round)
      for (std::size_t k = n_; k-- > 0;) x[k] = b[k] || (a[k] && x[next(k)]);
    return x;
  }

  const SyntaxTree& tree_;
  std::size_t prefix_, n_;
  const AtomOracle& atom_;
};

}  // namespace

bool holdsOnLasso(const SyntaxTree& tree, std::size_t prefix, std::size_t cycle,
                  const AtomOracle& atom) {
  assert(tree.ok() && cycle >= 1);
  return LassoEval(tree, prefix, cycle, atom).eval(tree.root)[0];
}

}  // namespace lockstep::testing
