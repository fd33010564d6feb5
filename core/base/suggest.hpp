#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace lockstep::core {

/// Edit distance between `a` and `b`: the fewest insertions, deletions, substitutions and swaps
/// of two adjacent characters that turn one into the other.
std::size_t editDistance(std::string_view a, std::string_view b);

/// Picks, among candidate names given one at a time, the one a mistyped name most likely meant:
/// the closest by editDistance, the first of equally close ones, and only when it is close
/// enough (at most a third of the typed name's length, at least 1, leading dashes not counted).
class NameSuggestion {
 public:
  explicit NameSuggestion(std::string_view typed);

  /// Offers one candidate; the typed name itself is never suggested.
  void consider(std::string_view candidate);
  /// The best candidate so far, if any is close enough.
  [[nodiscard]] const std::optional<std::string>& best() const { return best_; }

 private:
  std::string typed_;
  std::size_t limit_;
  std::size_t bestDistance_;
  std::optional<std::string> best_;
};

}  // namespace lockstep::core
