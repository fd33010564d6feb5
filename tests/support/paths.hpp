#pragma once

#include <filesystem>
#include <string>

#include "core/model/problem.hpp"

namespace lockstep::testing {

/// The repository's top folder.
std::filesystem::path sourceDir();
/// The shared inputs folder (test vectors, benchmark maps); may not exist outside CI.
std::filesystem::path sharedDir();
/// Loads a scenario from text, as if it were the file `test.yaml` in the repository's top folder.
core::Problem scenarioFromText(const std::string& yaml);
/// A scenario of the project's library, e.g. libraryFile("example-1.yaml").
std::filesystem::path libraryFile(const std::string& name);

}  // namespace lockstep::testing
