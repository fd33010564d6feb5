#include "maps/yaml_source.hpp"

#include <cmath>

#include "core/base/suggest.hpp"

namespace lockstep::maps::detail {
namespace {

std::vector<std::string_view> splitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

}  // namespace

YamlSource::YamlSource(std::string displayName, std::string text, std::string_view what)
    : name_(std::move(displayName)), text_(std::move(text)) {
  try {
    root_ = YAML::Load(text_);
  } catch (const YAML::Exception& e) {
    const int line = e.mark.line >= 0 ? e.mark.line + 1 : 1;
    const int col = e.mark.column >= 0 ? e.mark.column + 1 : 1;
    failAt(line, col, "invalid YAML: " + e.msg);
  }
  if (!root_.IsDefined() || root_.IsNull()) failAt(1, 1, "empty " + std::string(what) + " file");
  if (!root_.IsMap()) fail(root_, "the " + std::string(what) + " file must be a YAML mapping");
}

void YamlSource::fail(const YAML::Node& at, const std::string& message) const {
  const YAML::Mark m = at.Mark();
  failAt(m.line >= 0 ? m.line + 1 : 1, m.column >= 0 ? m.column + 1 : 1, message);
}

void YamlSource::failAt(int line, int column, const std::string& message) const {
  throw LoadError({name_, line, column, message});
}

void YamlSource::checkMapping(const YAML::Node& node, std::string_view what,
                              std::initializer_list<std::string_view> allowed) const {
  if (!node.IsMap()) fail(node, std::string(what) + " must be a mapping");
  std::vector<std::string> seen;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) fail(key, "keys of " + std::string(what) + " must be plain names");
    const std::string k = key.Scalar();
    bool ok = false;
    for (auto a : allowed) ok = ok || a == k;
    if (!ok) {
      core::NameSuggestion suggestion(k);
      std::string list;
      for (auto a : allowed) {
        list += (list.empty() ? "" : ", ") + std::string(a);
        suggestion.consider(a);
      }
      fail(key, "unknown key '" + k + "' in " + std::string(what) +
                    (suggestion.best() ? "; did you mean '" + *suggestion.best() + "'?"
                                       : " (expected " + list + ")"));
    }
    for (const auto& s : seen)
      if (s == k) fail(key, "duplicate key '" + k + "' in " + std::string(what));
    seen.push_back(k);
  }
}

YAML::Node YamlSource::get(const YAML::Node& map, std::string_view key) {
  for (auto it = map.begin(); it != map.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key) return it->second;
  return YAML::Node(YAML::NodeType::Undefined);
}

std::string YamlSource::scalar(const YAML::Node& node, std::string_view what) const {
  if (!node.IsScalar()) fail(node, "expected " + std::string(what));
  return node.Scalar();
}

double YamlSource::anyNumber(const YAML::Node& node, std::string_view what) const {
  if (!node.IsScalar()) fail(node, "expected " + std::string(what) + ", a number");
  try {
    return node.as<double>();
  } catch (const YAML::Exception&) {
    fail(node, "expected " + std::string(what) + ", a number, not '" + node.Scalar() + "'");
  }
}

double YamlSource::number(const YAML::Node& node, std::string_view what) const {
  const double v = anyNumber(node, what);
  if (!std::isfinite(v)) fail(node, std::string(what) + " must be a finite number");
  return v;
}

double YamlSource::positive(const YAML::Node& node, std::string_view what) const {
  const double v = number(node, what);
  if (!(v > 0)) fail(node, std::string(what) + " must be positive, not " + node.Scalar());
  return v;
}

void YamlSource::optionalPositive(const YAML::Node& map, std::string_view key,
                                  std::string_view what, double& out) const {
  if (auto v = get(map, key); v.IsDefined()) out = positive(v, what);
}

long long YamlSource::integer(const YAML::Node& node, std::string_view what) const {
  if (!node.IsScalar()) fail(node, "expected " + std::string(what) + ", an integer");
  try {
    return node.as<long long>();
  } catch (const YAML::Exception&) {
    fail(node, "expected " + std::string(what) + ", an integer, not '" + node.Scalar() + "'");
  }
}

std::pair<int, int> YamlSource::positionInScalar(const YAML::Node& node, std::size_t offset) const {
  const YAML::Mark m = node.Mark();
  int line = m.line >= 0 ? m.line : 0;
  int col = m.column >= 0 ? m.column : 0;
  const auto lines = splitLines(text_);
  if (static_cast<std::size_t>(line) >= lines.size()) return {line + 1, col + 1};
  const std::string_view here = lines[static_cast<std::size_t>(line)];
  const char c =
      static_cast<std::size_t>(col) < here.size() ? here[static_cast<std::size_t>(col)] : ' ';
  if (c == '|' || c == '>') {
    // Block scalar: content starts on the next line at its indentation.
    std::size_t l = static_cast<std::size_t>(line) + 1;
    std::size_t remaining = offset;
    std::size_t indent = std::string_view::npos;
    while (l < lines.size()) {
      const std::string_view s = lines[l];
      const std::size_t first = s.find_first_not_of(' ');
      if (first == std::string_view::npos) {
        if (remaining == 0) break;
        --remaining;  // an empty line is one '\n'
        ++l;
        continue;
      }
      if (indent == std::string_view::npos) indent = first;
      const std::size_t len = s.size() >= indent ? s.size() - indent : 0;
      if (remaining <= len)
        return {static_cast<int>(l) + 1, static_cast<int>(indent + remaining) + 1};
      remaining -= len + 1;
      ++l;
    }
    return {line + 2, 1};
  }
  if (c != '\'' && c != '"') return {line + 1, col + static_cast<int>(offset) + 1};
  // Quoted: walk the source, counting escapes ("\n", "''") and folded line breaks as one
  // character of the value each.
  std::size_t l = static_cast<std::size_t>(line), i = static_cast<std::size_t>(col) + 1;
  for (std::size_t produced = 0; produced < offset; ++produced) {
    if (l >= lines.size()) break;
    const std::string_view s = lines[l];
    if (i >= s.size()) {  // a line break inside the scalar folds into one character
      ++l;
      i = l < lines.size() ? lines[l].find_first_not_of(" \t") : 0;
      if (i == std::string_view::npos) i = 0;
      continue;
    }
    if (c == '"' && s[i] == '\\' && i + 1 < s.size()) {
      const char e = s[i + 1];
      i += 2 + (e == 'x' ? 2 : e == 'u' ? 4 : e == 'U' ? 8 : 0);
    } else if (c == '\'' && s[i] == '\'' && i + 1 < s.size() && s[i + 1] == '\'') {
      i += 2;
    } else {
      ++i;
    }
  }
  return {static_cast<int>(l) + 1, static_cast<int>(i) + 1};
}

std::string didYouMean(const core::NameSuggestion& suggestion) {
  return suggestion.best() ? " (did you mean '" + *suggestion.best() + "'?)" : std::string();
}

}  // namespace lockstep::maps::detail
