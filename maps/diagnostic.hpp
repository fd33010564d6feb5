#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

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

/// The whole content of an input file. Throws LoadError at 1:1 when it cannot be read, with the
/// system's reason ("cannot read scenario file: No such file or directory"), or when it is a
/// directory ("is a directory, not a scenario file"); `what` names the kind of file.
std::string readInputFile(const std::filesystem::path& file, std::string_view what);

}  // namespace lockstep::maps
