#include "maps/diagnostic.hpp"

namespace lockstep::maps {

std::string Diagnostic::str() const {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: " + message;
}

LoadError::LoadError(Diagnostic d) : std::runtime_error(d.str()), diag_(std::move(d)) {}

}  // namespace lockstep::maps
