#pragma once

#include <cstddef>
#include <functional>

#include "core/ltl/syntax.hpp"

namespace lockstep::testing {

/// Whether the atom node (At, In or Carry) holds at position i of a word.
using AtomOracle = std::function<bool(const core::ltl::SyntaxNode& atom, std::size_t i)>;

/// Direct finite-trace semantics of a parsed formula (all operators, G and X included) on a word
/// of `length` >= 1 letters followed by its last letter forever, at position 0. Written from the
/// definitions, with no normal form and no progression, as an oracle for the planners.
bool holdsOnWord(const core::ltl::SyntaxTree& tree, std::size_t length, const AtomOracle& atom);

}  // namespace lockstep::testing
