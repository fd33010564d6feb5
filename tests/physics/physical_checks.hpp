#pragma once

#include <cstdint>

#include "core/model/problem.hpp"
#include "physics/follower.hpp"

namespace lockstep::physics {

/// A hash of every sampled pose and time: equal hashes mean identical trajectories.
std::uint64_t hashOf(const SimulationResult& r);

/// GoogleTest expectations on a physical run: it finished; its events replay legally and
/// satisfy every spec (independent replay checker); no robot centre ever in a wall cell;
/// robots never closer than 90% of two radii; a carried object stays with its holder.
void expectValidPhysicalRun(const core::Problem& p, const SimulationResult& r);

/// The same for a finite run of a lasso plan (prefix and laps), whose specs hold on the infinite
/// run, not at its end: finished, legal, physically sound; the specs are the caller's to check
/// (testing::checkLasso).
void expectValidPhysicalLassoRun(const core::Problem& p, const SimulationResult& r);

/// No robot centre ever in a wall cell, robots never closer than 90% of two radii, a carried
/// object stays with its holder.
void expectPhysicallySound(const core::Problem& p, const SimulationResult& r);

}  // namespace lockstep::physics
