#include "maps/scenario_expect.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "maps/yaml_source.hpp"

namespace lockstep::maps {
namespace {

using detail::YamlSource;

// A finite number of at least `min` (or above it when `strict`), else a diagnostic at the value
// naming the key and what it takes.
double atLeast(const YamlSource& src, const YAML::Node& node, std::string_view key, double min,
               bool strict, std::string_view unit) {
  const std::string what = "expect: " + std::string(key);
  if (!node.IsScalar()) src.fail(node, what + " must be a number");
  double v = 0.0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    src.fail(node, what + " must be a number, not '" + node.Scalar() + "'");
  }
  std::ostringstream bound;
  bound << (strict ? "above " : "at least ") << min << (unit.empty() ? "" : " ") << unit;
  if (!std::isfinite(v) || v < min || (strict && v <= min))
    src.fail(node, what + " " + node.Scalar() + " is out of range: " + bound.str());
  return v;
}

bool boolean(const YamlSource& src, const YAML::Node& node, std::string_view key) {
  const std::string what = "expect: " + std::string(key);
  if (node.IsScalar() && (node.Scalar() == "true" || node.Scalar() == "false"))
    return node.Scalar() == "true";
  src.fail(node, what + " must be true or false");
}

// `key: N` (exactly) or `key: {max: N}` (at most); `key` names it in messages ("cost",
// "robots: r1: cycle_cost").
void readCost(const YamlSource& src, const YAML::Node& node, const std::string& key,
              std::optional<double>& exact, std::optional<double>& max) {
  if (node.IsMap()) {
    src.checkMapping(node, "expect: " + key, {"max"});
    const YAML::Node m = YamlSource::get(node, "max");
    if (!m.IsDefined()) src.fail(node, "expect: " + key + " needs 'max' (" + key + ": {max: N})");
    max = atLeast(src, m, key + " max", 0.0, false, "");
    return;
  }
  if (!node.IsScalar()) src.fail(node, "expect: " + key + " must be a number or {max: N}");
  exact = atLeast(src, node, key, 0.0, false, "");
}

// `robots: {NAME: {cost: ..., cycle_cost: ...}}`: every NAME one of the scenario's robots.
std::vector<RobotExpect> readRobots(const YamlSource& src, const YAML::Node& node) {
  if (!node.IsMap()) src.fail(node, "expect: robots must map robot names to {cost, cycle_cost}");
  std::vector<std::string> names;
  const YAML::Node robots = YamlSource::get(src.root(), "robots");
  if (robots.IsSequence())
    for (const YAML::Node& r : robots)
      if (r.IsMap() && YamlSource::get(r, "name").IsScalar())
        names.push_back(YamlSource::get(r, "name").Scalar());
  std::vector<RobotExpect> out;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string name = src.scalar(it->first, "expect: robots, a robot name");
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      std::string list;
      for (std::size_t i = 0; i < names.size(); ++i)
        list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
      src.fail(it->first, "unknown robot '" + name + "' in expect: robots" +
                              (list.empty() ? std::string() : " (expected " + list + ")"));
    }
    for (const RobotExpect& seen : out)
      if (seen.robot == name) src.fail(it->first, "robot '" + name + "' twice in expect: robots");
    const std::string what = "robots: " + name;
    src.checkMapping(it->second, "expect: " + what, {"cost", "cycle_cost"});
    RobotExpect r;
    r.robot = name;
    if (auto v = YamlSource::get(it->second, "cost"); v.IsDefined())
      readCost(src, v, what + " cost", r.cost, r.costMax);
    if (auto v = YamlSource::get(it->second, "cycle_cost"); v.IsDefined())
      readCost(src, v, what + " cycle_cost", r.cycleCost, r.cycleCostMax);
    out.push_back(std::move(r));
  }
  return out;
}

PhysicsExpect readPhysics(const YamlSource& src, const YAML::Node& node,
                          const std::filesystem::path& baseDir) {
  src.checkMapping(node, "expect: physics", {"max_time", "min_separation", "record", "tolerance"});
  PhysicsExpect p;
  if (auto v = YamlSource::get(node, "max_time"); v.IsDefined())
    p.maxTimeSeconds = atLeast(src, v, "physics max_time", 0.0, true, "s");
  if (auto v = YamlSource::get(node, "min_separation"); v.IsDefined())
    p.minSeparationM = atLeast(src, v, "physics min_separation", 0.0, false, "m");
  if (auto v = YamlSource::get(node, "tolerance"); v.IsDefined())
    p.toleranceM = atLeast(src, v, "physics tolerance", 0.0, false, "m");
  if (auto v = YamlSource::get(node, "record"); v.IsDefined()) {
    const std::string name = src.scalar(v, "expect: physics record, a file name");
    if (name.empty()) src.fail(v, "expect: physics record must name a file");
    p.record = baseDir / name;
  }
  return p;
}

std::string plannerList(std::span<const std::string_view> planners) {
  std::string s;
  for (std::size_t i = 0; i < planners.size(); ++i)
    s += (i == 0 ? "" : i + 1 == planners.size() ? " or " : ", ") + std::string(planners[i]);
  return s;
}

}  // namespace

std::optional<ScenarioExpect> loadExpectFromString(const std::string& text,
                                                   const std::string& displayName,
                                                   const std::filesystem::path& baseDir,
                                                   std::span<const std::string_view> planners) {
  const YamlSource src(displayName, text, "scenario");
  const YAML::Node node = YamlSource::get(src.root(), "expect");
  if (!node.IsDefined()) return std::nullopt;
  src.checkMapping(node, "expect",
                   {"planner", "satisfied", "cost", "cycle_cost", "robots", "physics"});
  ScenarioExpect e;
  if (auto v = YamlSource::get(node, "planner"); v.IsDefined()) {
    const std::string name = src.scalar(v, "expect: planner, a planner name");
    bool known = false;
    for (std::string_view p : planners) known = known || p == name;
    if (!known)
      src.fail(v,
               "unknown planner '" + name + "' in expect (expected " + plannerList(planners) + ")");
    e.planner = name;
  }
  if (auto v = YamlSource::get(node, "satisfied"); v.IsDefined())
    e.satisfied = boolean(src, v, "satisfied");
  if (auto v = YamlSource::get(node, "cost"); v.IsDefined())
    readCost(src, v, "cost", e.cost, e.costMax);
  if (auto v = YamlSource::get(node, "cycle_cost"); v.IsDefined())
    readCost(src, v, "cycle_cost", e.cycleCost, e.cycleCostMax);
  if (auto v = YamlSource::get(node, "robots"); v.IsDefined()) e.robots = readRobots(src, v);
  if (auto v = YamlSource::get(node, "physics"); v.IsDefined())
    e.physics = readPhysics(src, v, baseDir);
  return e;
}

std::optional<ScenarioExpect> loadExpect(const std::filesystem::path& file,
                                         std::span<const std::string_view> planners) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw LoadError({file.string(), 1, 1, "cannot read scenario file"});
  std::ostringstream ss;
  ss << in.rdbuf();
  return loadExpectFromString(ss.str(), file.string(), file.parent_path(), planners);
}

}  // namespace lockstep::maps
