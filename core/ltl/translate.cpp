#include "core/ltl/translate.hpp"

#include <string>

namespace lockstep::core::ltl {
namespace {

class Translator {
 public:
  Translator(const SyntaxTree& tree, FormulaStore& store, const NameResolver& names,
             CompileOptions options)
      : tree_(tree), store_(store), names_(names), full_(options.fullLtl) {}

  CompileResult run() {
    CompileResult r;
    r.formula = nnf(tree_.root, true);
    r.errors = std::move(errors_);
    return r;
  }

 private:
  FormulaId fail(std::size_t pos, std::string msg) {
    if (errors_.empty()) errors_.push_back({pos, std::move(msg)});
    return store_.falseF();
  }

  std::optional<Atom> atom(const SyntaxNode& n) {
    Atom a;
    auto region = [&](const std::string& name, std::size_t pos) -> std::optional<RegionId> {
      auto r = names_.region(name);
      if (!r) fail(pos, "unknown region '" + name + "'");
      return r;
    };
    auto object = [&](const std::string& name, std::size_t pos) -> std::optional<ObjectId> {
      auto o = names_.object(name);
      if (!o) fail(pos, "unknown object '" + name + "'");
      return o;
    };
    switch (n.op) {
      case SyntaxOp::At: {
        a.kind = AtomKind::At;
        auto r = region(n.name1, n.name1Pos);
        if (!r) return std::nullopt;
        a.region = *r;
        return a;
      }
      case SyntaxOp::In: {
        a.kind = AtomKind::In;
        auto o = object(n.name1, n.name1Pos);
        if (!o) return std::nullopt;
        auto r = region(n.name2, n.name2Pos);
        if (!r) return std::nullopt;
        a.object = *o;
        a.region = *r;
        return a;
      }
      default: {
        a.kind = AtomKind::Carry;
        auto o = object(n.name1, n.name1Pos);
        if (!o) return std::nullopt;
        a.object = *o;
        return a;
      }
    }
  }

  FormulaId nnf(int index, bool positive) {
    if (!errors_.empty()) return store_.falseF();
    const SyntaxNode& n = tree_.node(index);
    switch (n.op) {
      case SyntaxOp::True:
        return positive ? store_.trueF() : store_.falseF();
      case SyntaxOp::False:
        return positive ? store_.falseF() : store_.trueF();
      case SyntaxOp::At:
      case SyntaxOp::In:
      case SyntaxOp::Carry: {
        auto a = atom(n);
        if (!a) return store_.falseF();
        return positive ? store_.atom(*a) : store_.notAtom(*a);
      }
      case SyntaxOp::Not:
        return nnf(n.left, !positive);
      case SyntaxOp::And:
      case SyntaxOp::Or: {
        const bool conj = (n.op == SyntaxOp::And) == positive;
        FormulaId l = nnf(n.left, positive);
        FormulaId r = nnf(n.right, positive);
        return conj ? store_.andOf(l, r) : store_.orOf(l, r);
      }
      case SyntaxOp::Implies: {
        // a -> b == !a | b;  !(a -> b) == a & !b
        FormulaId l = nnf(n.left, !positive);
        FormulaId r = nnf(n.right, positive);
        return positive ? store_.orOf(l, r) : store_.andOf(l, r);
      }
      case SyntaxOp::Until: {
        if (!positive && !full_)
          return fail(n.pos,
                      "negated 'U' is not co-safe (it becomes a release); "
                      "specifications must be co-safe");
        FormulaId l = nnf(n.left, positive);
        FormulaId r = nnf(n.right, positive);
        // !(a U b) == !a R !b
        return positive ? store_.until(l, r) : store_.release(l, r);
      }
      case SyntaxOp::Finally: {
        if (!positive && !full_)
          return fail(n.pos,
                      "negated 'F' is not co-safe (it means 'always not'); "
                      "specifications must be co-safe");
        FormulaId a = nnf(n.left, positive);
        return positive ? store_.finally(a) : store_.release(store_.falseF(), a);
      }
      case SyntaxOp::Globally: {
        if (!full_)
          return fail(n.pos, "'G' (always) is not allowed: specifications must be co-safe");
        FormulaId a = nnf(n.left, positive);
        return positive ? store_.release(store_.falseF(), a) : store_.finally(a);
      }
      case SyntaxOp::Next:
        if (!full_)
          return fail(n.pos, "'X' (next) is not allowed: specifications are LTL without next");
        return fail(n.pos,
                    "'X' (next) is not allowed: the team's run serializes robots, so 'next' has "
                    "no meaning that survives stuttering (specifications are LTL without next)");
      case SyntaxOp::Release: {
        if (!full_)
          return fail(n.pos, "'R' (release) is not allowed: specifications must be co-safe");
        FormulaId l = nnf(n.left, positive);
        FormulaId r = nnf(n.right, positive);
        // !(a R b) == !a U !b
        return positive ? store_.release(l, r) : store_.until(l, r);
      }
      case SyntaxOp::WeakUntil: {
        if (!full_)
          return fail(n.pos, "'W' (weak until) is not allowed: specifications must be co-safe");
        // a W b == b R (a | b);  !(a W b) == !b U (!a & !b)
        FormulaId l = nnf(n.left, positive);
        FormulaId r = nnf(n.right, positive);
        return positive ? store_.release(r, store_.orOf(l, r))
                        : store_.until(r, store_.andOf(l, r));
      }
    }
    return fail(n.pos, "unknown operator");
  }

  const SyntaxTree& tree_;
  FormulaStore& store_;
  const NameResolver& names_;
  bool full_;
  std::vector<LtlError> errors_;
};

}  // namespace

CompileResult translate(const SyntaxTree& tree, FormulaStore& store, const NameResolver& names,
                        CompileOptions options) {
  if (!tree.ok()) {
    CompileResult r;
    r.formula = store.falseF();
    r.errors = tree.errors.empty() ? std::vector<LtlError>{{0, "empty formula"}} : tree.errors;
    return r;
  }
  return Translator(tree, store, names, options).run();
}

CompileResult compileSpec(std::string_view text, FormulaStore& store, const NameResolver& names,
                          CompileOptions options) {
  if (text.size() > kMaxSpecLength) {
    CompileResult r;
    r.formula = store.falseF();
    r.errors.push_back(
        {0, "specification is longer than " + std::to_string(kMaxSpecLength) + " characters"});
    return r;
  }
  SyntaxTree tree = parseLtl(text);
  if (tree.nodes.size() > kMaxSpecNodes) {
    CompileResult r;
    r.formula = store.falseF();
    r.errors.push_back({0, "specification has more than " + std::to_string(kMaxSpecNodes) +
                               " operators and atoms"});
    return r;
  }
  return translate(tree, store, names, options);
}

}  // namespace lockstep::core::ltl
