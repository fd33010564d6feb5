#include "maps/map_yaml.hpp"

#include <set>

#include "core/ltl/syntax.hpp"
#include "maps/map_server.hpp"

namespace lockstep::maps::detail {

core::Workspace workspaceFromYaml(const YamlSource& src, const YAML::Node& map,
                                  const std::filesystem::path& baseDir,
                                  const std::string& defaultName,
                                  std::optional<double> cellSizeOverride) {
  if (map.IsMap() && YamlSource::get(map, "image").IsDefined() &&
      !YamlSource::get(map, "grid").IsDefined())
    return workspaceFromMapServer(src, map, baseDir, defaultName, cellSizeOverride);
  if (cellSizeOverride) src.fail(map, kCellSizeOnlyForMapServer);
  src.checkMapping(map, "the map", {"name", "cell_size", "grid", "names"});

  std::string name = defaultName;
  if (auto n = YamlSource::get(map, "name"); n.IsDefined()) name = src.scalar(n, "a map name");
  double cellSize = 1.0;
  if (auto c = YamlSource::get(map, "cell_size"); c.IsDefined())
    cellSize = src.positive(c, "cell_size");

  const YAML::Node grid = YamlSource::get(map, "grid");
  if (!grid.IsDefined()) src.fail(map, "the map has no 'grid'");
  const std::string text = src.scalar(grid, "the grid as a string of '.' and '#' rows");
  std::vector<std::vector<bool>> rows;
  rows.emplace_back();
  bool anyFree = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (ch == '\n') {
      rows.emplace_back();
    } else if (ch == '.') {
      rows.back().push_back(true);
      anyFree = true;
    } else if (ch == '#') {
      rows.back().push_back(false);
    } else if (ch == '\r') {
      continue;
    } else {
      const auto [line, col] = src.positionInScalar(grid, i);
      const std::string shown = ch == ' '    ? "a space"
                                : ch == '\t' ? "a tab"
                                             : std::string("'") + ch + "'";
      src.failAt(line, col,
                 "invalid grid character " + shown + " (use '.' for a free cell, '#' for a wall)");
    }
  }
  while (!rows.empty() && rows.back().empty()) rows.pop_back();
  if (!anyFree) src.fail(grid, "the grid has no free cell");

  std::vector<std::pair<std::string, core::Cell>> aliases;
  if (auto names = YamlSource::get(map, "names"); names.IsDefined()) {
    if (!names.IsMap()) src.fail(names, "'names' must map region names to [row, col]");
    // The workspace without aliases knows which default names exist.
    const core::Workspace plain(name, rows, cellSize);
    std::set<std::string> used;
    std::set<core::Cell> cells;
    for (auto it = names.begin(); it != names.end(); ++it) {
      const std::string alias = src.scalar(it->first, "a region name");
      if (!core::ltl::isIdentifier(alias))
        src.fail(it->first, "'" + alias +
                                "' is not a valid region name (letters, digits, '_', '.', '-', not "
                                "starting with a digit)");
      if (!used.insert(alias).second) src.fail(it->first, "duplicate region name '" + alias + "'");
      const YAML::Node v = it->second;
      if (!v.IsSequence() || v.size() != 2)
        src.fail(v, "region '" + alias + "' needs a cell [row, col]");
      const long long r = src.integer(v[0], "a row");
      const long long c = src.integer(v[1], "a column");
      if (r < 0 || c < 0 || r >= plain.rows() || c >= plain.cols())
        src.fail(v, "cell [" + std::to_string(r) + ", " + std::to_string(c) + "] of region '" +
                        alias + "' is outside the " + std::to_string(plain.rows()) + "x" +
                        std::to_string(plain.cols()) + " grid");
      const core::Cell cell{static_cast<int>(r), static_cast<int>(c)};
      if (!plain.isFree(cell))
        src.fail(v, "cell [" + std::to_string(r) + ", " + std::to_string(c) + "] of region '" +
                        alias + "' is a wall");
      if (!cells.insert(cell).second)
        src.fail(v,
                 "cell [" + std::to_string(r) + ", " + std::to_string(c) + "] already has a name");
      if (auto other = plain.findRegion(alias); other && plain.cellOf(*other) != cell)
        src.fail(it->first, "region name '" + alias + "' is the default name of another cell");
      aliases.push_back({alias, cell});
    }
  }
  return core::Workspace(std::move(name), std::move(rows), cellSize, aliases);
}

}  // namespace lockstep::maps::detail
