#include "tests/support/paths.hpp"

#include <cstdlib>

namespace lockstep::testing {

std::filesystem::path sourceDir() {
  return LOCKSTEP_SOURCE_DIR;
}

std::filesystem::path sharedDir() {
  if (const char* env = std::getenv("LOCKSTEP_SHARED_DIR")) return env;
  return LOCKSTEP_SHARED_DIR;
}

std::filesystem::path libraryFile(const std::string& name) {
  return sourceDir() / "maps" / "library" / name;
}

}  // namespace lockstep::testing
