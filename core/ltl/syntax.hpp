#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace lockstep::core::ltl {

/// Operators of the surface syntax, including X, which is parsed only to be rejected
/// (G, R, W are accepted only when full LTL is allowed, see translate).
enum class SyntaxOp : std::uint8_t {
  True,
  False,
  At,
  In,
  Carry,
  Not,
  And,
  Or,
  Implies,
  Until,
  Finally,
  Globally,
  Next,
  Release,
  WeakUntil,
};

/// One node of a parsed formula. Children are indices into SyntaxTree::nodes.
struct SyntaxNode {
  SyntaxOp op = SyntaxOp::True;
  std::size_t pos = 0;  ///< 0-based offset of the operator (or atom keyword) in the text
  int left = -1;        ///< first operand (unary operand for prefix operators)
  int right = -1;       ///< second operand of binary operators
  std::string name1;    ///< at(R): R; in(O,R): O; carry(O): O
  std::string name2;    ///< in(O,R): R
  std::size_t name1Pos = 0;
  std::size_t name2Pos = 0;
};

/// A parse error: `offset` is the 0-based character offset in the formula text.
struct LtlError {
  std::size_t offset = 0;
  std::string message;
};

/// A parsed formula as written (no normalisation). `root` is -1 when parsing failed.
struct SyntaxTree {
  std::vector<SyntaxNode> nodes;
  int root = -1;
  std::vector<LtlError> errors;  ///< empty on success; parsing stops at the first error

  [[nodiscard]] bool ok() const { return errors.empty() && root >= 0; }
  [[nodiscard]] const SyntaxNode& node(int i) const { return nodes[static_cast<std::size_t>(i)]; }
};

/// Parses the contract's grammar (loosest first): `->` (right assoc.), `|`, `&`, `U`, `R`, `W`
/// (right assoc.), prefix `!`, `F`, `<>`, `G`, `[]`; atoms `at(R)`, `in(O, R)`, `carry(O)`,
/// `true`, `false`. `X` is parsed too so that translate can point at it.
/// Never throws; errors are collected in the result.
SyntaxTree parseLtl(std::string_view text);

/// Printable operator name, e.g. "U" or "G".
std::string_view opName(SyntaxOp op);

/// True for identifiers `[A-Za-z_][A-Za-z0-9_.-]*`.
bool isIdentifier(std::string_view s);

}  // namespace lockstep::core::ltl
