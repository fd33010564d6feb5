#include "tests/support/random_scenario.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "maps/map_loader.hpp"
#include "maps/scenario_loader.hpp"

namespace lockstep::testing {

std::size_t SeededChoices::below(std::size_t n) {
  state_ += 0x9e3779b97f4a7c15ull;
  std::uint64_t z = state_;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return n <= 1 ? 0 : static_cast<std::size_t>(z % n);
}

std::size_t ByteChoices::below(std::size_t n) {
  if (n <= 1 || next_ >= bytes_.size()) return 0;
  return bytes_[next_++] % n;
}

ScenarioShape tinyShape() {
  return {};
}

ScenarioShape smallShape() {
  ScenarioShape s;
  s.maxRobots = 4;
  s.maxObjects = 3;
  s.maxCells = 20;
  s.libraryMaps = true;
  return s;
}

ScenarioShape wideShape() {
  ScenarioShape s;
  s.maxRobots = 8;
  s.maxObjects = 6;
  s.maxCells = 30;
  s.libraryMaps = true;
  s.disturbances = true;
  return s;
}

namespace {

// The library's map files (not its scenarios), in a fixed order.
const std::vector<std::string>& libraryMaps() {
  static const std::vector<std::string> files = {"corridor.yaml", "warehouse-small.map.yaml"};
  return files;
}

std::vector<std::string> libraryRegions(const std::filesystem::path& dir, const std::string& file) {
  static std::map<std::filesystem::path, std::vector<std::string>> cache;
  const std::filesystem::path path = dir / file;
  auto it = cache.find(path);
  if (it == cache.end()) {
    const core::Workspace ws = maps::loadMap(path);
    std::vector<std::string> names;
    for (std::size_t r = 0; r < ws.regionCount(); ++r)
      names.push_back(ws.regionName(core::RegionId::fromIndex(r)));
    it = cache.emplace(path, std::move(names)).first;
  }
  return it->second;
}

// A random grid with walls and ragged rows, as a `map:` value; `regions` receives the names of
// its free cells by the contract's numbering (and one alias now and then).
std::string randomGrid(Choices& c, std::size_t maxCells, std::vector<std::string>& regions) {
  const std::size_t rows = 1 + c.below(std::min<std::size_t>(4, maxCells));
  const std::size_t cols = 1 + c.below(std::max<std::size_t>(1, maxCells / rows));
  std::vector<std::string> grid(rows);
  for (auto& row : grid) {
    const std::size_t len = c.chance(15) ? 1 + c.below(cols) : cols;
    for (std::size_t k = 0; k < len; ++k) row += c.chance(18) ? '#' : '.';
  }
  if (grid[0].empty() || grid[0][0] == '#') grid[0][0] = '.';
  std::size_t width = 0;
  for (const auto& row : grid) width = std::max(width, row.size());
  std::string alias, aliasAt;
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t k = 0; k < grid[r].size(); ++k)
      if (grid[r][k] == '.') regions.push_back("p" + std::to_string(r * width + k + 1));
  if (c.chance(15)) {
    const std::size_t pick = c.below(regions.size());
    std::size_t seen = 0;
    for (std::size_t r = 0; r < rows && alias.empty(); ++r)
      for (std::size_t k = 0; k < grid[r].size() && alias.empty(); ++k)
        if (grid[r][k] == '.' && seen++ == pick) {
          alias = c.chance(50) ? "dock" : "bay-" + std::to_string(pick) + ".x";
          aliasAt = "[" + std::to_string(r) + ", " + std::to_string(k) + "]";
          regions[pick] = alias;
        }
  }
  std::string text;
  for (const auto& row : grid) text += row + "\\n";
  std::string map = "{grid: \"" + text + "\"";
  if (!alias.empty()) map += ", names: {" + alias + ": " + aliasAt + "}";
  return map + "}";
}

class SpecMaker {
 public:
  SpecMaker(Choices& c, const std::vector<std::string>& regions,
            const std::vector<std::string>& objects)
      : c_(c), regions_(regions), objects_(objects) {}

  std::string spec() {
    if (c_.chance(55)) return momentary();
    return coSafe(1 + c_.below(3));
  }

 private:
  const std::string& region() { return regions_[c_.below(regions_.size())]; }
  const std::string& object() { return objects_[c_.below(objects_.size())]; }

  std::string atom() {
    const std::size_t k = objects_.empty() ? 0 : c_.below(3);
    if (k == 0) return "at(" + region() + ")";
    if (k == 1) return "in(" + object() + (c_.chance(50) ? ", " : ",") + region() + ")";
    return "carry(" + object() + ")";
  }

  // A formula without temporal operators: negation may go anywhere in it.
  std::string prop(std::size_t depth) {
    const std::size_t k = depth == 0 ? c_.below(3) : c_.below(7);
    switch (k) {
      case 0:
      case 1:
        return atom();
      case 2:
        return c_.chance(90) ? "!" + atom() : "true";
      case 3:
        return "(" + prop(depth - 1) + " & " + prop(depth - 1) + ")";
      case 4:
        return "(" + prop(depth - 1) + " | " + prop(depth - 1) + ")";
      case 5:
        return "!(" + prop(depth - 1) + (c_.chance(50) ? " | " : " -> ") + prop(depth - 1) + ")";
      default:
        return c_.chance(95) ? "!" + prop(depth - 1) : "false";
    }
  }

  // Any syntactically co-safe formula.
  std::string coSafe(std::size_t depth) {
    if (depth == 0) return prop(1);
    const std::size_t d = depth - 1;
    switch (c_.below(10)) {
      case 0:
      case 1:
        return (c_.chance(80) ? "F " : "<> ") + wrap(coSafe(d));
      case 2:
      case 3:
        return "(" + (c_.chance(60) ? prop(1) : coSafe(d)) + " U " + coSafe(d) + ")";
      case 4:
        return "(" + coSafe(d) + " & " + coSafe(d) + ")";
      case 5:
        return "(" + coSafe(d) + " | " + coSafe(d) + ")";
      case 6:
        return "(" + prop(1) + " -> " + coSafe(d) + ")";
      case 7:  // negations that vanish once pushed inward
        if (c_.chance(50)) return "!(!" + wrap(coSafe(d)) + ")";
        return "!(" + prop(0) + " -> !" + wrap(coSafe(d)) + ")";
      default:
        return prop(2);
    }
  }

  static std::string wrap(const std::string& f) { return "(" + f + ")"; }

  // Specs whose satisfaction hangs on one moment: an until, a drop that satisfies, a re-pick.
  std::string momentary() {
    const std::string a = region(), b = region();
    if (objects_.empty()) {
      switch (c_.below(4)) {
        case 0:
          return "!at(" + a + ") U at(" + b + ")";
        case 1:
          return "F (at(" + a + ") & F at(" + b + "))";
        case 2:
          return "F at(" + a + ") & !at(" + b + ") U at(" + a + ")";
        default:
          return "(at(" + a + ") | at(" + b + ")) U at(" + region() + ")";
      }
    }
    const std::string o = object();
    switch (c_.below(11)) {
      case 0:
        return "!at(" + a + ") U in(" + o + ", " + b + ")";
      case 1:
        return "F (in(" + o + ", " + a + ") & F carry(" + o + "))";
      case 2:
        return "F carry(" + o + ") & F at(" + a + ")";
      case 3:
        return "!carry(" + o + ") U at(" + a + ")";
      case 4:
        return "F (in(" + o + ", " + a + ") & F in(" + o + ", " + b + "))";
      case 5:
        return "!in(" + o + ", " + a + ") U (carry(" + o + ") & at(" + b + "))";
      case 6:
        return "F (carry(" + o + ") & F (at(" + a + ") & !carry(" + o + ")))";
      case 7:
        return "F (carry(" + o + ") & at(" + a + "))";
      case 8:
        return "!carry(" + o + ") U in(" + object() + ", " + a + ")";
      case 9:
        return "F in(" + o + ", " + a + ") & (!at(" + b + ") U carry(" + o + "))";
      default:
        return "F (at(" + a + ") & in(" + o + ", " + b + "))";
    }
  }

  Choices& c_;
  const std::vector<std::string>& regions_;
  const std::vector<std::string>& objects_;
};

std::string randomCosts(Choices& c) {
  static const char* const kWeights[] = {"1", "2", "3", "0.5", "1.5"};
  std::string out;
  for (const char* key : {"move", "pick", "drop"}) {
    if (!c.chance(40)) continue;
    out += (out.empty() ? "" : ", ") + std::string(key) + ": " + kWeights[c.below(5)];
  }
  return out.empty() ? out : "{" + out + "}";
}

std::string robotName(Choices& c, std::size_t i) {
  return (c.chance(90) ? "r" : "bot_") + std::to_string(i + 1);
}

}  // namespace

RandomScenario randomScenario(Choices& c, const ScenarioShape& shape,
                              const std::filesystem::path& libraryDir) {
  RandomScenario s;
  s.name = "random";
  std::vector<std::string> regions;
  if (shape.libraryMaps && c.chance(30)) {
    s.map = libraryMaps()[c.below(libraryMaps().size())];
    regions = libraryRegions(libraryDir, s.map);
  } else {
    s.map = randomGrid(c, shape.maxCells, regions);
  }
  const std::size_t robots = shape.minRobots + c.below(shape.maxRobots - shape.minRobots + 1);
  const std::size_t objects = c.below(shape.maxObjects + 1);
  std::vector<std::string> objectNames;
  for (std::size_t j = 0; j < objects; ++j) {
    objectNames.push_back((c.chance(90) ? "o" : "tote-") + std::to_string(j + 1));
    s.objects.push_back({objectNames.back(), regions[c.below(regions.size())]});
  }
  SpecMaker specs(c, regions, objectNames);
  for (std::size_t i = 0; i < robots; ++i)
    s.robots.push_back(
        {robotName(c, i), regions[c.below(regions.size())], specs.spec(), randomCosts(c)});
  if (shape.disturbances && c.chance(40)) {
    std::size_t after = 0;
    std::vector<bool> left(robots, false);
    const std::size_t count = 1 + c.below(3);
    for (std::size_t k = 0; k < count; ++k) {
      after += c.below(4);
      const std::string at = "{after: " + std::to_string(after) + ", ";
      const std::size_t kind = c.below(3);
      const std::size_t who = c.below(robots);
      if (kind == 0 && !left[who] && robots > 1) {
        left[who] = true;
        s.disturbances.push_back(at + "leave: " + s.robots[who].name + "}");
      } else if (kind == 1 || objects == 0) {
        const std::string costs = randomCosts(c);
        s.disturbances.push_back(at + "join: {name: late" + std::to_string(k + 1) + ", start: " +
                                 regions[c.below(regions.size())] + ", spec: \"" + specs.spec() +
                                 "\"" + (costs.empty() ? "" : ", costs: " + costs) + "}}");
      } else {
        s.disturbances.push_back(at + "displace: {object: " + objectNames[c.below(objects)] +
                                 ", to: " + regions[c.below(regions.size())] + "}}");
      }
    }
  }
  return s;
}

std::string RandomScenario::yaml() const {
  std::ostringstream out;
  out << "name: " << name << "\nmap: " << map << "\nrobots:\n";
  for (const auto& r : robots) {
    out << "  - {name: " << r.name << ", start: " << r.start << ", spec: \"" << r.spec << "\"";
    if (!r.costs.empty()) out << ", costs: " << r.costs;
    out << "}\n";
  }
  if (!objects.empty()) {
    out << "objects:\n";
    for (const auto& o : objects) out << "  - {name: " << o.name << ", start: " << o.start << "}\n";
  }
  if (!disturbances.empty()) {
    out << "disturbances:\n";
    for (const auto& d : disturbances) out << "  - " << d << "\n";
  }
  return out.str();
}

core::Problem loadRandomScenario(const std::string& yaml, const std::filesystem::path& libraryDir) {
  return maps::loadScenarioFromString(yaml, "random.yaml", libraryDir);
}

std::vector<RandomScenario> shrinkCandidates(const RandomScenario& s) {
  std::vector<RandomScenario> out;
  for (std::size_t k = 0; k < s.disturbances.size(); ++k) {
    RandomScenario t = s;
    t.disturbances.erase(t.disturbances.begin() + static_cast<std::ptrdiff_t>(k));
    out.push_back(std::move(t));
  }
  for (std::size_t i = 0; s.robots.size() > 1 && i < s.robots.size(); ++i) {
    RandomScenario t = s;
    t.robots.erase(t.robots.begin() + static_cast<std::ptrdiff_t>(i));
    out.push_back(std::move(t));
  }
  for (std::size_t j = 0; j < s.objects.size(); ++j) {
    RandomScenario t = s;
    t.objects.erase(t.objects.begin() + static_cast<std::ptrdiff_t>(j));
    out.push_back(std::move(t));
  }
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    if (!s.robots[i].costs.empty()) {
      RandomScenario t = s;
      t.robots[i].costs.clear();
      out.push_back(std::move(t));
    }
    if (s.robots[i].spec == "true") continue;
    RandomScenario t = s;
    t.robots[i].spec = "true";
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace lockstep::testing
