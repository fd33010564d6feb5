#pragma once

#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/base/suggest.hpp"
#include "maps/diagnostic.hpp"

namespace lockstep::maps::detail {

/// One YAML document together with its text and display name, for positioned errors.
/// Internal to maps/: yaml-cpp types do not leave this library.
class YamlSource {
 public:
  /// Parses `text`; throws LoadError for syntax errors and for an empty document.
  YamlSource(std::string displayName, std::string text, std::string_view what);

  [[nodiscard]] const YAML::Node& root() const { return root_; }
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const std::string& text() const { return text_; }

  /// Throws LoadError at the node's position.
  [[noreturn]] void fail(const YAML::Node& at, const std::string& message) const;
  /// Throws LoadError at a 1-based line and column.
  [[noreturn]] void failAt(int line, int column, const std::string& message) const;

  /// Checks that `node` is a mapping whose keys are all in `allowed` and unique. An unknown key
  /// fails with "did you mean" the closest allowed key, or with the list of allowed keys.
  void checkMapping(const YAML::Node& node, std::string_view what,
                    std::initializer_list<std::string_view> allowed) const;
  /// The value of `key` in a mapping, or an undefined node.
  static YAML::Node get(const YAML::Node& map, std::string_view key);

  /// A scalar string; fails with "expected WHAT".
  std::string scalar(const YAML::Node& node, std::string_view what) const;
  /// A number, possibly infinite or NaN (`.inf`, `-.inf`, `.nan`); fails with "expected WHAT".
  double anyNumber(const YAML::Node& node, std::string_view what) const;
  /// A finite number; fails with "expected WHAT".
  double number(const YAML::Node& node, std::string_view what) const;
  /// A finite number > 0.
  double positive(const YAML::Node& node, std::string_view what) const;
  /// Sets `out` to the positive number at `key` of `map`, when the key is present.
  void optionalPositive(const YAML::Node& map, std::string_view key, std::string_view what,
                        double& out) const;
  /// An integer.
  long long integer(const YAML::Node& node, std::string_view what) const;

  /// Position (1-based line, column) of character `offset` of the string value of a scalar
  /// node, following plain, quoted and block styles.
  [[nodiscard]] std::pair<int, int> positionInScalar(const YAML::Node& node,
                                                     std::size_t offset) const;

 private:
  std::string name_;
  std::string text_;
  YAML::Node root_;
};

/// " (did you mean 'NAME'?)" for the suggestion's best candidate, or "" when there is none.
std::string didYouMean(const core::NameSuggestion& suggestion);

}  // namespace lockstep::maps::detail
