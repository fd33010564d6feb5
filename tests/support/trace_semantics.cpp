#include "tests/support/trace_semantics.hpp"

#include <vector>

namespace lockstep::testing {
namespace {

using core::ltl::SyntaxOp;

class Evaluator {
 public:
  Evaluator(const core::ltl::SyntaxTree& t, std::size_t n, const AtomOracle& atom)
      : t_(t), n_(n), atom_(atom), memo_(t.nodes.size() * n, -1) {}

  bool eval(int node, std::size_t i) {
    if (i >= n_) i = n_ - 1;  // the last letter repeats forever
    signed char& m = memo_[static_cast<std::size_t>(node) * n_ + i];
    if (m < 0) m = compute(node, i) ? 1 : 0;
    return m == 1;
  }

 private:
  bool compute(int node, std::size_t i) {
    const auto& x = t_.node(node);
    const std::size_t last = n_ - 1;
    switch (x.op) {
      case SyntaxOp::True:
        return true;
      case SyntaxOp::False:
        return false;
      case SyntaxOp::At:
      case SyntaxOp::In:
      case SyntaxOp::Carry:
        return atom_(x, i);
      case SyntaxOp::Not:
        return !eval(x.left, i);
      case SyntaxOp::And:
        return eval(x.left, i) && eval(x.right, i);
      case SyntaxOp::Or:
        return eval(x.left, i) || eval(x.right, i);
      case SyntaxOp::Implies:
        return !eval(x.left, i) || eval(x.right, i);
      case SyntaxOp::Next:
        return eval(x.left, i + 1);
      case SyntaxOp::Finally:
        for (std::size_t j = i; j <= last; ++j)
          if (eval(x.left, j)) return true;
        return false;
      case SyntaxOp::Globally:
        for (std::size_t j = i; j <= last; ++j)
          if (!eval(x.left, j)) return false;
        return true;
      case SyntaxOp::Until:
        for (std::size_t j = i; j <= last; ++j) {
          if (eval(x.right, j)) return true;
          if (!eval(x.left, j)) return false;
        }
        return false;
      case SyntaxOp::WeakUntil:
        for (std::size_t j = i; j <= last; ++j) {
          if (eval(x.right, j)) return true;
          if (!eval(x.left, j)) return false;
        }
        return true;
      case SyntaxOp::Release:  // a R b == !(!a U !b)
        for (std::size_t j = i; j <= last; ++j) {
          if (!eval(x.right, j)) return false;
          if (eval(x.left, j)) return true;
        }
        return true;
    }
    return false;
  }

  const core::ltl::SyntaxTree& t_;
  std::size_t n_;
  const AtomOracle& atom_;
  std::vector<signed char> memo_;
};

}  // namespace

bool holdsOnWord(const core::ltl::SyntaxTree& tree, std::size_t length, const AtomOracle& atom) {
  if (length == 0 || tree.root < 0) return false;
  return Evaluator(tree, length, atom).eval(tree.root, 0);
}

}  // namespace lockstep::testing
