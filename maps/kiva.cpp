#include "maps/kiva.hpp"

#include <regex>
#include <sstream>

namespace lockstep::maps {
namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l)) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    out.push_back(l);
  }
  return out;
}

}  // namespace

bool looksLikeKiva(const std::string& text) {
  static const std::regex header("^\\s*[0-9]+\\s+[0-9]+\\s*\r?(\n|$)");
  return std::regex_search(text.substr(0, 64), header);
}

core::Workspace loadKivaMap(const std::string& text, const std::string& displayName) {
  const auto ls = lines(text);
  auto fail = [&](std::size_t line, int col, const std::string& msg) {
    throw LoadError({displayName, static_cast<int>(line) + 1, col, msg});
  };
  auto number = [&](std::size_t line, const char* what) {
    if (line >= ls.size()) fail(line, 1, std::string("missing ") + what);
    std::istringstream in(ls[line]);
    long long v = -1;
    std::string extra;
    if (!(in >> v) || v < 0 || (in >> extra))
      fail(line, 1, std::string("expected ") + what + ", a non-negative integer");
    return v;
  };
  long long rows = 0, cols = 0;
  {
    std::istringstream in(ls.empty() ? "" : ls[0]);
    std::string extra;
    if (!(in >> rows >> cols) || rows <= 0 || cols <= 0 || rows > 100000 || cols > 100000 ||
        (in >> extra))
      fail(0, 1, "expected 'rows cols' on the first line of a MAPD map");
  }
  const long long endpoints = number(1, "the number of endpoints");
  const long long agents = number(2, "the number of agents");
  number(3, "the time limit");
  std::vector<std::vector<bool>> grid;
  std::vector<std::pair<std::string, core::Cell>> aliases;
  long long e = 0, r = 0;
  for (long long row = 0; row < rows; ++row) {
    const std::size_t li = static_cast<std::size_t>(4 + row);
    if (li >= ls.size())
      fail(li, 1, "map has " + std::to_string(row) + " rows, header says " + std::to_string(rows));
    const std::string& l = ls[li];
    if (static_cast<long long>(l.size()) != cols)
      fail(li, static_cast<int>(std::min<long long>(static_cast<long long>(l.size()), cols)) + 1,
           "row has " + std::to_string(l.size()) + " cells, header says " + std::to_string(cols));
    std::vector<bool> cells(static_cast<std::size_t>(cols));
    for (long long c = 0; c < cols; ++c) {
      const char ch = l[static_cast<std::size_t>(c)];
      const core::Cell cell{static_cast<int>(row), static_cast<int>(c)};
      if (ch == 'e')
        aliases.push_back({"e" + std::to_string(e++), cell});
      else if (ch == 'r')
        aliases.push_back({"park" + std::to_string(r++), cell});
      else if (ch != '.' && ch != '@')
        fail(li, static_cast<int>(c) + 1, std::string("invalid MAPD map character '") + ch + "'");
      cells[static_cast<std::size_t>(c)] = ch != '@';
    }
    grid.push_back(std::move(cells));
  }
  if (e != endpoints)
    fail(1, 1,
         "header says " + std::to_string(endpoints) + " endpoints, the grid has " +
             std::to_string(e));
  if (r != agents)
    fail(2, 1,
         "header says " + std::to_string(agents) + " agents, the grid has " + std::to_string(r));
  return core::Workspace(std::filesystem::path(displayName).stem().string(), std::move(grid), 1.0,
                         aliases);
}

std::vector<KivaTask> loadKivaTasks(const std::filesystem::path& file, int endpoints) {
  const auto ls = lines(readInputFile(file, "task"));
  auto fail = [&](std::size_t line, const std::string& msg) {
    throw LoadError({file.string(), static_cast<int>(line) + 1, 1, msg});
  };
  long long count = -1;
  {
    std::istringstream in(ls.empty() ? "" : ls[0]);
    if (!(in >> count) || count < 0) fail(0, "expected the number of tasks");
  }
  // The benchmark's task files repeat a single number on the second line; skip such lines.
  std::size_t first = 1;
  while (first < ls.size() && std::regex_match(ls[first], std::regex("\\s*[0-9]+\\s*"))) ++first;
  std::vector<KivaTask> tasks;
  for (long long i = 0; i < count; ++i) {
    const std::size_t li = first + static_cast<std::size_t>(i);
    if (li >= ls.size())
      fail(li, "file has " + std::to_string(i) + " tasks, header says " + std::to_string(count));
    std::istringstream in(ls[li]);
    KivaTask t;
    if (!(in >> t.release >> t.pickup >> t.delivery))
      fail(li, "expected 'release pickup delivery ...'");
    if (t.pickup < 0 || t.pickup >= endpoints || t.delivery < 0 || t.delivery >= endpoints)
      fail(li, "endpoint out of range (the map has " + std::to_string(endpoints) + ")");
    tasks.push_back(t);
  }
  return tasks;
}

std::string kivaScenario(const std::filesystem::path& mapFile,
                         const std::filesystem::path& tasksFile, std::size_t k,
                         const std::string& mapRef) {
  const core::Workspace ws = loadKivaMap(readInputFile(mapFile, "map"), mapFile.string());
  int endpoints = 0, parks = 0;
  while (ws.findRegion("e" + std::to_string(endpoints))) ++endpoints;
  while (ws.findRegion("park" + std::to_string(parks))) ++parks;
  const auto tasks = loadKivaTasks(tasksFile, endpoints);
  if (k > tasks.size()) k = tasks.size();
  if (parks == 0) throw LoadError({mapFile.string(), 3, 1, "the map has no agents"});
  std::vector<std::string> specs(static_cast<std::size_t>(parks));
  std::ostringstream out;
  out << "# " << k << " tasks of " << tasksFile.filename().string() << " on "
      << mapFile.filename().string() << " (MAPD benchmark); release times are ignored.\n";
  out << "name: " << ws.name() << "-" << k << "\n";
  out << "map: " << mapRef << "\n";
  for (std::size_t i = 0; i < k; ++i) {
    std::string& s = specs[i % specs.size()];
    s += (s.empty() ? "" : " & ") + std::string("F in(t") + std::to_string(i) + ", e" +
         std::to_string(tasks[i].delivery) + ")";
  }
  out << "robots:\n";
  for (int r = 0; r < parks; ++r) {
    out << "  - {name: r" << r << ", start: park" << r << ", spec: \""
        << (specs[static_cast<std::size_t>(r)].empty() ? "true"
                                                       : specs[static_cast<std::size_t>(r)])
        << "\"}\n";
  }
  if (k > 0) out << "objects:\n";
  for (std::size_t i = 0; i < k; ++i)
    out << "  - {name: t" << i << ", start: e" << tasks[i].pickup << "}\n";
  return out.str();
}

}  // namespace lockstep::maps
