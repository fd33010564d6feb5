#pragma once

#include <cstddef>
#include <vector>

#include "core/model/problem.hpp"

namespace lockstep::render {

/// Per region of the workspace: the robots (indices, in order) for which it is a keep-out
/// region, to draw it hatched. A region is one for robot r when a top-level conjunct of r's
/// spec is an invariant `G psi` (psi without temporal operators) that entering the region can
/// break: for some truth of psi's other atoms (carry, in), psi is false with r in the region
/// and true with r somewhere else (`G !at(p2)`, `G (carry(o1) -> !at(p7))`,
/// `[] (at(p1) | at(p2))` for every region but p1 and p2). Specs with more than 10 such other
/// atoms in one invariant are not examined (nothing drawn for that invariant).
std::vector<std::vector<std::size_t>> keepOutRegions(const core::Problem& problem);

}  // namespace lockstep::render
