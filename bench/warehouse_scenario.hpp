#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "core/model/problem.hpp"
#include "maps/generator.hpp"
#include "maps/map_loader.hpp"
#include "maps/scenario_loader.hpp"

namespace lockstep::bench {

/// A generated team with mixed specs (`lockstep generate --mix`) on the MovingAI map `mapFile`
/// of data/movingai, e.g. "warehouse-10-20-10-2-1.map".
inline core::Problem warehouseScenario(const std::string& mapFile, std::size_t robots,
                                       std::size_t objects, std::uint64_t seed) {
  const std::filesystem::path map = std::filesystem::path(LOCKSTEP_DATA_DIR) / "movingai" / mapFile;
  const core::Workspace ws = maps::loadMap(map);
  maps::GenerateOptions g;
  g.robots = robots;
  g.objects = objects;
  g.mix = true;
  g.seed = seed;
  const std::string text = maps::generateScenario(ws, map.string(), g);
  return maps::loadScenarioFromString(text, "warehouse-bench.yaml", map.parent_path());
}

}  // namespace lockstep::bench

namespace lockstep::bench {

/// The 50-robot warehouse of warehouseScenario (n robots, n objects, mixed specs) with a
/// quarter of the robots on specs that are not co-safe: robots 4, 12, 20, ... patrol the place
/// of their object and of another object, robots 8, 16, 24, ... shuttle their object between
/// its place and its delivery target forever and never carry it into the first keep-out
/// region; both stay out of two keep-out regions (the places of the last two objects) and
/// keep the next robot's object out of the first one (an invariant that robot must keep).
inline core::Problem warehouseLassoScenario(const std::string& mapFile, std::size_t n,
                                            std::uint64_t seed) {
  const std::filesystem::path map = std::filesystem::path(LOCKSTEP_DATA_DIR) / "movingai" / mapFile;
  const core::Workspace ws = maps::loadMap(map);
  maps::GenerateOptions g;
  g.robots = g.objects = n;
  g.mix = true;
  g.seed = seed;
  std::string text = maps::generateScenario(ws, map.string(), g);
  // Region of "  - {name: oK, start: R}" and the delivery target of robot K's spec.
  auto objectStart = [&](std::size_t k) {
    const std::string key = "{name: o" + std::to_string(k) + ", start: ";
    const std::size_t at = text.find(key) + key.size();
    return text.substr(at, text.find('}', at) - at);
  };
  auto lineOf = [&](std::size_t k) {
    const std::size_t at = text.find("{name: r" + std::to_string(k) + ", ");
    return std::make_pair(at, text.find('\n', at));
  };
  const std::string k1 = objectStart(n), k2 = objectStart(n - 1);
  for (std::size_t r = 4; r + 1 < n; r += 4) {
    const auto [begin, end] = lineOf(r);
    const std::string line = text.substr(begin, end - begin);
    const std::string o = "o" + std::to_string(r), next = "o" + std::to_string(r + 1);
    // The delivery target: the region of the first "in(oR, " not preceded by '!'.
    std::string target;
    for (std::size_t at = line.find("in(" + o + ", "); at != std::string::npos;
         at = line.find("in(" + o + ", ", at + 1)) {
      if (at > 0 && line[at - 1] == '!') continue;
      const std::size_t from = at + o.size() + 5;
      target = line.substr(from, line.find(')', from) - from);
      break;
    }
    const std::string keepOut =
        "G !at(" + k1 + ") & G !at(" + k2 + ") & G !in(" + next + ", " + k1 + ")";
    const std::string spec = r % 8 == 4 ? "G F at(" + objectStart(r) + ") & G F at(" +
                                              objectStart((r + 10) % (n - 2) + 1) + ") & " + keepOut
                                        : "G F in(" + o + ", " + objectStart(r) + ") & G F in(" +
                                              o + ", " + target + ") & G (carry(" + o +
                                              ") -> !at(" + k1 + ")) & " + keepOut;
    const std::size_t s = line.find("spec: ");
    text.replace(begin + s, end - begin - s, "spec: \"" + spec + "\"}");
  }
  return maps::loadScenarioFromString(text, "warehouse-lasso-bench.yaml", map.parent_path(),
                                      {.fullLtl = true});
}

}  // namespace lockstep::bench
