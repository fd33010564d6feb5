#include "core/base/suggest.hpp"

#include <algorithm>
#include <vector>

namespace lockstep::core {

std::size_t editDistance(std::string_view a, std::string_view b) {
  // Optimal string alignment over three rows of the dynamic programme.
  const std::size_t n = b.size();
  std::vector<std::size_t> before(n + 1), prev(n + 1), cur(n + 1);
  for (std::size_t j = 0; j <= n; ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= n; ++j) {
      const std::size_t subst = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        cur[j] = std::min(cur[j], before[j - 2] + 1);
    }
    std::swap(before, prev);
    std::swap(prev, cur);
  }
  return prev[n];
}

NameSuggestion::NameSuggestion(std::string_view typed) : typed_(typed) {
  const std::size_t letters = typed.size() - std::min(typed.find_first_not_of('-'), typed.size());
  limit_ = std::max<std::size_t>(1, letters / 3);
  bestDistance_ = limit_ + 1;
}

void NameSuggestion::consider(std::string_view candidate) {
  if (candidate == typed_) return;
  // The distance is at least the difference in length: skip what cannot win.
  const std::size_t gap = candidate.size() > typed_.size() ? candidate.size() - typed_.size()
                                                           : typed_.size() - candidate.size();
  if (gap >= bestDistance_) return;
  const std::size_t d = editDistance(typed_, candidate);
  if (d < bestDistance_) {
    bestDistance_ = d;
    best_ = std::string(candidate);
  }
}

}  // namespace lockstep::core
