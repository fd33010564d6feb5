#include "maps/map_loader.hpp"

#include <sstream>

#include "maps/kiva.hpp"
#include "maps/map_yaml.hpp"
#include "maps/yaml_source.hpp"

namespace lockstep::maps {
namespace {

std::string stem(const std::string& displayName) {
  return std::filesystem::path(displayName).stem().string();
}

bool looksLikeMovingAi(const std::string& text) {
  std::size_t i = 0;
  while (i < text.size() &&
         (text[i] == ' ' || text[i] == '\t' || text[i] == '\r' || text[i] == '\n'))
    ++i;
  return text.compare(i, 5, "type ") == 0;
}

}  // namespace

core::Workspace loadMap(const std::filesystem::path& file, std::optional<double> cellSize) {
  return loadMapFromString(readInputFile(file, "map"), file.string(), cellSize);
}

core::Workspace loadMapFromString(const std::string& text, const std::string& displayName,
                                  std::optional<double> cellSize) {
  const bool movingAi = looksLikeMovingAi(text);
  if (cellSize && (movingAi || looksLikeKiva(text)))
    throw LoadError({displayName, 1, 1, detail::kCellSizeOnlyForMapServer});
  if (movingAi) return loadMovingAi(text, displayName);
  if (looksLikeKiva(text)) return loadKivaMap(text, displayName);
  detail::YamlSource src(displayName, text, "map");
  return detail::workspaceFromYaml(src, src.root(),
                                   std::filesystem::path(displayName).parent_path(),
                                   stem(displayName), cellSize);
}

core::Workspace loadMovingAi(const std::string& text, const std::string& displayName) {
  auto fail = [&](int line, int col, const std::string& msg) -> void {
    throw LoadError({displayName, line, col, msg});
  };
  std::vector<std::string> lines;
  {
    std::size_t start = 0;
    while (start < text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string::npos) end = text.size();
      std::string l = text.substr(start, end - start);
      if (!l.empty() && l.back() == '\r') l.pop_back();
      lines.push_back(std::move(l));
      start = end + 1;
    }
  }
  long long height = -1, width = -1;
  std::size_t li = 0;
  auto header = [&](const char* key, long long* out) {
    if (li >= lines.size())
      fail(static_cast<int>(li) + 1, 1,
           std::string("missing '") + key + "' line in MovingAI header");
    std::istringstream ls(lines[li]);
    std::string k, extra;
    ls >> k;
    if (k != key)
      fail(static_cast<int>(li) + 1, 1,
           std::string("expected '") + key + "' in MovingAI header, found '" + k + "'");
    if (out) {
      long long v = -1;
      if (!(ls >> v) || v <= 0 || v > 100000)
        fail(static_cast<int>(li) + 1, static_cast<int>(k.size()) + 2,
             std::string("'") + key + "' must be a positive integer");
      *out = v;
    } else {
      std::string t;
      ls >> t;
      if (std::string(key) == "type" && t != "octile")
        fail(static_cast<int>(li) + 1, 6,
             "unsupported MovingAI map type '" + t + "' (expected octile)");
    }
    if (ls >> extra)
      fail(static_cast<int>(li) + 1, 1, "unexpected text after '" + std::string(key) + "'");
    ++li;
  };
  while (li < lines.size() && lines[li].find_first_not_of(" \t") == std::string::npos) ++li;
  header("type", nullptr);
  header("height", &height);
  header("width", &width);
  header("map", nullptr);
  if (static_cast<long long>(width) * height > 50'000'000) fail(2, 1, "map is too large");
  std::vector<std::vector<bool>> rows;
  bool anyFree = false;
  for (long long r = 0; r < height; ++r, ++li) {
    if (li >= lines.size())
      fail(static_cast<int>(li) + 1, 1,
           "map has " + std::to_string(r) + " rows, header says height " + std::to_string(height));
    const std::string& l = lines[li];
    if (static_cast<long long>(l.size()) != width)
      fail(static_cast<int>(li) + 1,
           static_cast<int>(std::min<std::size_t>(l.size(), static_cast<std::size_t>(width))) + 1,
           "row has " + std::to_string(l.size()) + " cells, header says width " +
               std::to_string(width));
    std::vector<bool> row(static_cast<std::size_t>(width));
    for (long long c = 0; c < width; ++c) {
      const char ch = l[static_cast<std::size_t>(c)];
      if (ch == '.' || ch == 'G') {
        row[static_cast<std::size_t>(c)] = true;
        anyFree = true;
      } else if (ch != '@' && ch != 'O' && ch != 'T' && ch != 'S' && ch != 'W') {
        fail(static_cast<int>(li) + 1, static_cast<int>(c) + 1,
             std::string("invalid MovingAI map character '") + ch + "'");
      }
    }
    rows.push_back(std::move(row));
  }
  for (; li < lines.size(); ++li)
    if (lines[li].find_first_not_of(" \t") != std::string::npos)
      fail(static_cast<int>(li) + 1, 1, "unexpected text after the last map row");
  if (!anyFree) fail(1, 1, "map has no free cell");
  return core::Workspace(stem(displayName), std::move(rows), 1.0);
}

}  // namespace lockstep::maps
