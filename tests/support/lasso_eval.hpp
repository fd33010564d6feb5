#pragma once

#include <cstddef>

#include "tests/support/trace_semantics.hpp"

namespace lockstep::testing {

/// Direct semantics of a parsed formula (every operator but X) on the ultimately periodic word
/// w(0) ... w(prefix - 1) (w(prefix) ... w(prefix + cycle - 1))^omega, at position 0, with
/// `cycle` >= 1. Written from the fixpoint characterisations (U and F least, G, R, W greatest)
/// over the lasso's positions, with no normal form and no automaton: an oracle for
/// ltl::Buchi and the lasso planner. X is rejected (asserts).
bool holdsOnLasso(const core::ltl::SyntaxTree& tree, std::size_t prefix, std::size_t cycle,
                  const AtomOracle& atom);

}  // namespace lockstep::testing
