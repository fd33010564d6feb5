#pragma once

#include <filesystem>

namespace lockstep::testing {

/// The repository's top folder.
std::filesystem::path sourceDir();
/// The shared inputs folder (test vectors, benchmark maps); may not exist outside CI.
std::filesystem::path sharedDir();
/// A scenario of the project's library, e.g. libraryFile("example-1.yaml").
std::filesystem::path libraryFile(const std::string& name);

}  // namespace lockstep::testing
