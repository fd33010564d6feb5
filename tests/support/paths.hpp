#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/model/problem.hpp"

namespace lockstep::testing {

/// The repository's top folder.
std::filesystem::path sourceDir();
/// The data folder of the repository (test vectors, benchmark maps): data/, or LOCKSTEP_DATA_DIR.
std::filesystem::path dataDir();
/// The test vectors (data/testvectors) with their exact optima, from optimal.json, in file
/// order: (file name, optimum). Empty when the file is missing.
std::vector<std::pair<std::string, double>> testVectorOptima();
/// Loads a scenario from text, as if it were the file `test.yaml` in the repository's top folder.
core::Problem scenarioFromText(const std::string& yaml);
/// A scenario made by the scenario generator (mixed specs) on an inline grid, e.g.
/// ".....\n.#.#.\n.....": the same arguments give the same scenario.
core::Problem generatedScenario(const std::string& grid, std::size_t robots, std::size_t objects,
                                std::uint64_t seed);
/// A scenario of the project's library, e.g. libraryFile("example-1.yaml").
std::filesystem::path libraryFile(const std::string& name);

}  // namespace lockstep::testing
