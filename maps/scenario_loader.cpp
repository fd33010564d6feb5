#include "maps/scenario_loader.hpp"

#include <algorithm>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

#include "core/ltl/dfa.hpp"
#include "core/ltl/translate.hpp"
#include "maps/map_loader.hpp"
#include "maps/map_yaml.hpp"
#include "maps/scenario_faults.hpp"
#include "maps/scenario_physics.hpp"
#include "maps/yaml_source.hpp"

namespace lockstep::maps {
namespace {

using detail::YamlSource;

core::Workspace loadScenarioMap(const YamlSource& src, const YAML::Node& mapNode,
                                const std::filesystem::path& baseDir,
                                const std::string& scenarioName) {
  if (mapNode.IsMap())
    return detail::workspaceFromYaml(src, mapNode, baseDir, scenarioName + "-map");
  const std::string path = src.scalar(mapNode, "a map file path or an inline map");
  if (path.empty()) src.fail(mapNode, "empty map path");
  const std::filesystem::path file =
      std::filesystem::path(path).is_absolute() ? std::filesystem::path(path) : baseDir / path;
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    src.fail(mapNode,
             "map file '" + path + "' is a directory (" + file.lexically_normal().string() + ")");
  if (!std::filesystem::is_regular_file(file, ec))
    src.fail(mapNode, "map file '" + path + "' not found (looked for " +
                          file.lexically_normal().string() + ")");
  return loadMap(file);
}

bool looksLikeDefaultName(const std::string& name) {
  static const std::regex defaultName("p[0-9]+");
  return std::regex_match(name, defaultName);
}

// " (did you mean 'NAME'?)" for the region of `ws` closest to `name`, or "". A default name
// (pK) is not "corrected" to another cell's number: it gets the range of the cells' names.
std::string closestRegion(const core::Workspace& ws, const std::string& name) {
  const bool numbered = looksLikeDefaultName(name);
  core::NameSuggestion suggestion(name);
  for (std::size_t i = 0; i < ws.regionCount(); ++i) {
    const auto r = core::RegionId::fromIndex(i);
    const std::string n = ws.regionName(r);
    if (!numbered || n != ws.defaultName(ws.cellOf(r))) suggestion.consider(n);
  }
  if (numbered && !suggestion.best())
    return " (the map's cells are p1 to p" +
           std::to_string(static_cast<long long>(ws.rows()) * ws.cols()) + ")";
  return detail::didYouMean(suggestion);
}

// The same for the objects (or robots) of a scenario.
template <class Defs>
std::string closestName(const Defs& defs, const std::string& name) {
  core::NameSuggestion suggestion(name);
  for (const auto& d : defs) suggestion.consider(d.name);
  return detail::didYouMean(suggestion);
}

// An LTL error message with a suggestion for the unknown region or object it names.
std::string withSuggestion(const core::Problem& p, const std::string& message) {
  for (const std::string_view kind : {"unknown region '", "unknown object '"}) {
    if (!message.starts_with(kind) || !message.ends_with('\'')) continue;
    const std::string name = message.substr(kind.size(), message.size() - kind.size() - 1);
    return message + (kind == "unknown region '" ? closestRegion(p.workspace, name)
                                                 : closestName(p.objects, name));
  }
  return message;
}

core::RegionId region(const YamlSource& src, const core::Workspace& ws, const YAML::Node& node,
                      const std::string& who) {
  const std::string name = src.scalar(node, "a region name");
  if (auto r = ws.findRegion(name)) return *r;
  if (auto r = ws.findReplacedDefault(name))
    src.fail(node, "unknown region '" + name + "' for " + who + " (that cell is named '" +
                       ws.regionName(*r) + "')");
  static const std::regex defaultName("p([0-9]+)");
  std::smatch m;
  if (std::regex_match(name, m, defaultName) && m[1].str().size() < 9) {
    const long long k = std::stoll(m[1].str()) - 1;
    if (k >= 0 && k < static_cast<long long>(ws.rows()) * ws.cols()) {
      const int r = static_cast<int>(k / ws.cols()), c = static_cast<int>(k % ws.cols());
      src.fail(node, who + " starts in '" + name + "', a wall cell (row " + std::to_string(r) +
                         ", column " + std::to_string(c) + ")");
    }
  }
  src.fail(node, "unknown region '" + name + "' for " + who + closestRegion(ws, name));
}

// `what` is "robot" or "object".
std::string identifier(const YamlSource& src, const YAML::Node& node, std::string_view what) {
  const std::string s = src.scalar(node, "a " + std::string(what) + " name");
  if (!core::ltl::isIdentifier(s))
    src.fail(node, "'" + s + "' is not a valid " + std::string(what) +
                       " name (letters, digits, '_', '.', '-', not starting with a digit)");
  return s;
}

}  // namespace

core::Problem loadScenarioFromString(const std::string& text, const std::string& displayName,
                                     const std::filesystem::path& baseDir, LoadOptions options) {
  YamlSource src(displayName, text, "scenario");
  const YAML::Node& root = src.root();
  src.checkMapping(root, "the scenario",
                   {"name", "map", "robots", "objects", "physics", "disturbances", "expect"});

  std::string name = std::filesystem::path(displayName).stem().string();
  if (auto n = YamlSource::get(root, "name"); n.IsDefined())
    name = src.scalar(n, "a scenario name");

  const YAML::Node mapNode = YamlSource::get(root, "map");
  if (!mapNode.IsDefined()) src.fail(root, "the scenario has no 'map'");
  core::Workspace ws = loadScenarioMap(src, mapNode, baseDir, name);

  core::Problem p{name, std::move(ws), {}, {}, {}, {}, {}, {}};

  // Objects first: specs refer to them.
  std::vector<YAML::Node> objectNodes;
  if (auto objs = YamlSource::get(root, "objects"); objs.IsDefined() && !objs.IsNull()) {
    if (!objs.IsSequence()) src.fail(objs, "'objects' must be a list");
    std::set<std::string> seen;
    for (const YAML::Node& o : objs) {
      src.checkMapping(o, "an object", {"name", "start"});
      const YAML::Node n = YamlSource::get(o, "name");
      if (!n.IsDefined()) src.fail(o, "an object needs a 'name'");
      const std::string on = identifier(src, n, "object");
      if (!seen.insert(on).second) src.fail(n, "duplicate object name '" + on + "'");
      const YAML::Node s = YamlSource::get(o, "start");
      if (!s.IsDefined()) src.fail(o, "object '" + on + "' needs a 'start' region");
      p.objects.push_back({on, region(src, p.workspace, s, "object '" + on + "'")});
    }
  }

  const YAML::Node robots = YamlSource::get(root, "robots");
  if (!robots.IsDefined()) src.fail(root, "the scenario has no 'robots'");
  if (!robots.IsSequence()) src.fail(robots, "'robots' must be a list");
  if (robots.size() == 0) src.fail(robots, "the scenario needs at least one robot");
  std::set<std::string> seen;
  const core::ltl::NameResolver names{[&](std::string_view r) { return p.workspace.findRegion(r); },
                                      [&](std::string_view o) { return p.findObject(o); }};
  auto parseRobot = [&](const YAML::Node& r) {
    src.checkMapping(r, "a robot", {"name", "start", "spec", "costs"});
    const YAML::Node n = YamlSource::get(r, "name");
    if (!n.IsDefined()) src.fail(r, "a robot needs a 'name'");
    core::RobotDef def;
    def.name = identifier(src, n, "robot");
    if (!seen.insert(def.name).second) src.fail(n, "duplicate robot name '" + def.name + "'");
    const YAML::Node s = YamlSource::get(r, "start");
    if (!s.IsDefined()) src.fail(r, "robot '" + def.name + "' needs a 'start' region");
    def.start = region(src, p.workspace, s, "robot '" + def.name + "'");

    def.specText = "true";
    const YAML::Node spec = YamlSource::get(r, "spec");
    if (spec.IsDefined()) def.specText = src.scalar(spec, "a specification string");
    auto compiled =
        core::ltl::compileSpec(def.specText, p.formulas, names, {.fullLtl = options.fullLtl});
    if (!compiled.ok()) {
      const auto& e = compiled.errors.front();
      const auto [line, col] = src.positionInScalar(spec, e.offset);
      src.failAt(line, col,
                 "in the spec of " + def.name + ", column " + std::to_string(e.offset + 1) + ": " +
                     withSuggestion(p, e.message));
    }
    def.spec = compiled.formula;
    if (p.formulas.atomsOf(def.spec).size() > core::ltl::Dfa::kMaxAtoms)
      src.fail(spec, "the spec of " + def.name + " mentions more than " +
                         std::to_string(core::ltl::Dfa::kMaxAtoms) + " distinct atoms");

    if (auto c = YamlSource::get(r, "costs"); c.IsDefined()) {
      src.checkMapping(c, "costs", {"move", "pick", "drop"});
      src.optionalPositive(c, "move", "the move cost", def.costs.move);
      src.optionalPositive(c, "pick", "the pick cost", def.costs.pick);
      src.optionalPositive(c, "drop", "the drop cost", def.costs.drop);
    }
    return def;
  };
  for (const YAML::Node& r : robots) p.robots.push_back(parseRobot(r));

  // Extension: changes to the team and the world during the run.
  if (auto ds = YamlSource::get(root, "disturbances"); ds.IsDefined() && !ds.IsNull()) {
    if (!ds.IsSequence()) src.fail(ds, "'disturbances' must be a list");
    for (const YAML::Node& d : ds) {
      if (detail::isFault(d)) {
        p.faults.push_back(detail::readFault(src, d, p));
        continue;
      }
      src.checkMapping(d, "a disturbance", {"after", "leave", "join", "displace"});
      const YAML::Node after = YamlSource::get(d, "after");
      if (!after.IsDefined())
        src.fail(d, "a disturbance needs 'after' (a number of events) or 'time' (seconds)");
      const double k = src.number(after, "a number of events");
      if (k < 0 || k != static_cast<double>(static_cast<long long>(k)) || k > 1e9)
        src.fail(after, "'after' must be a whole number of events, 0 or more");
      core::Disturbance dist;
      dist.after = static_cast<std::size_t>(k);
      const YAML::Node leave = YamlSource::get(d, "leave");
      const YAML::Node join = YamlSource::get(d, "join");
      const YAML::Node displace = YamlSource::get(d, "displace");
      const int kinds = leave.IsDefined() + join.IsDefined() + displace.IsDefined();
      if (kinds != 1) src.fail(d, "a disturbance needs exactly one of 'leave', 'join', 'displace'");
      if (leave.IsDefined()) {
        dist.kind = core::Disturbance::Kind::Leave;
        const std::string rn = src.scalar(leave, "a robot name");
        const auto r = p.findRobot(rn);
        if (!r) src.fail(leave, "unknown robot '" + rn + "' leaves" + closestName(p.robots, rn));
        dist.robot = *r;
      } else if (join.IsDefined()) {
        dist.kind = core::Disturbance::Kind::Join;
        if (!join.IsMap()) src.fail(join, "'join' must be a robot: {name, start, spec, costs}");
        core::RobotDef def = parseRobot(join);
        def.initiallyPresent = false;
        dist.robot = core::RobotId::fromIndex(p.robots.size());
        p.robots.push_back(std::move(def));
      } else {
        dist.kind = core::Disturbance::Kind::Displace;
        src.checkMapping(displace, "'displace'", {"object", "to"});
        const YAML::Node o = YamlSource::get(displace, "object");
        const YAML::Node to = YamlSource::get(displace, "to");
        if (!o.IsDefined() || !to.IsDefined())
          src.fail(displace, "'displace' needs 'object' and 'to'");
        const std::string on = src.scalar(o, "an object name");
        const auto obj = p.findObject(on);
        if (!obj)
          src.fail(o, "unknown object '" + on + "' to displace" + closestName(p.objects, on));
        dist.object = *obj;
        dist.to = region(src, p.workspace, to, "the displaced object '" + on + "'");
      }
      p.disturbances.push_back(dist);
    }
    std::stable_sort(
        p.disturbances.begin(), p.disturbances.end(),
        [](const core::Disturbance& a, const core::Disturbance& b) { return a.after < b.after; });
    std::stable_sort(
        p.faults.begin(), p.faults.end(),
        [](const core::Fault& a, const core::Fault& b) { return a.timeSeconds < b.timeSeconds; });
  }

  p.physics = detail::readPhysics(src, root, mapNode, p.workspace.cellSize());
  return p;
}

core::Problem loadScenario(const std::filesystem::path& file, LoadOptions options) {
  return loadScenarioFromString(readInputFile(file, "scenario"), file.string(), file.parent_path(),
                                options);
}

}  // namespace lockstep::maps
