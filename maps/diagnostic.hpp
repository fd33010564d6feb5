#pragma once

#include <stdexcept>
#include <string>

namespace lockstep::maps {

/// A message about an input file, positioned at a 1-based line and column.
struct Diagnostic {
  std::string file;
  int line = 1;
  int column = 1;
  std::string message;

  /// `FILE:LINE:COLUMN: error: MESSAGE`, the one-line form the command line prints.
  [[nodiscard]] std::string str() const;
};

/// Thrown at the load boundary when a map or scenario file is bad. Carries where and why.
class LoadError : public std::runtime_error {
 public:
  explicit LoadError(Diagnostic d);
  [[nodiscard]] const Diagnostic& diagnostic() const { return diag_; }

 private:
  Diagnostic diag_;
};

}  // namespace lockstep::maps
