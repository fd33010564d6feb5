#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "core/model/problem.hpp"

namespace lockstep::testing {

/// Where the random scenario generator takes its decisions from.
class Choices {
 public:
  virtual ~Choices() = default;
  /// A number in [0, n); n >= 1.
  virtual std::size_t below(std::size_t n) = 0;
  /// True with probability about percent / 100.
  bool chance(std::size_t percent) { return below(100) < percent; }
};

/// Choices from a seed (SplitMix64): the same seed gives the same scenarios on every platform.
class SeededChoices final : public Choices {
 public:
  explicit SeededChoices(std::uint64_t seed) : state_(seed) {}
  std::size_t below(std::size_t n) override;

 private:
  std::uint64_t state_;
};

/// Choices read from bytes (a fuzzer's input): one byte per choice, 0 once they run out.
/// The bytes must outlive this object.
class ByteChoices final : public Choices {
 public:
  explicit ByteChoices(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
  std::size_t below(std::size_t n) override;

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t next_ = 0;
};

/// How large and how varied the generated scenarios are.
struct ScenarioShape {
  std::size_t minRobots = 1, maxRobots = 3;
  std::size_t maxObjects = 2;
  std::size_t maxCells = 12;  ///< cells of a random grid (walls included)
  bool libraryMaps = false;   ///< may also use the map files of maps/library
  bool disturbances = false;  ///< may add leave, join and displace disturbances
};

/// Tiny scenarios that the reference search solves: 1-3 robots, 0-2 objects, <= 12 cells.
ScenarioShape tinyShape();
/// Small scenarios for every planner: 1-4 robots, 0-3 objects, random grids and library maps.
ScenarioShape smallShape();
/// Everything the generator makes: 1-8 robots, 0-6 objects, disturbances.
ScenarioShape wideShape();

/// A generated scenario as parts, so that a finding can be made smaller part by part.
struct RandomScenario {
  struct Robot {
    std::string name, start, spec, costs;  ///< costs: a YAML flow mapping or empty
  };
  struct Object {
    std::string name, start;
  };
  std::string name;
  std::string map;  ///< the value of `map:` (a library file name or an inline mapping)
  std::vector<Robot> robots;
  std::vector<Object> objects;
  std::vector<std::string> disturbances;  ///< YAML flow mappings, in `after` order

  /// The scenario in the contract's format.
  [[nodiscard]] std::string yaml() const;
};

/// A random valid scenario: specs from the whole co-safe grammar (with a bias toward specs where
/// momentary states matter: until, drops that satisfy, objects picked again), per-robot costs
/// and, when the shape allows, disturbances. `libraryDir` holds the library maps.
RandomScenario randomScenario(Choices& choices, const ScenarioShape& shape,
                              const std::filesystem::path& libraryDir);

/// Loads a generated scenario through the real loader (maps/), map paths relative to
/// `libraryDir`. Throws maps::LoadError when the text is not valid.
core::Problem loadRandomScenario(const std::string& yaml, const std::filesystem::path& libraryDir);

/// Smaller variants of `s`, each one step smaller (a robot, an object or a disturbance fewer,
/// a spec replaced by a part of it or by true), for shrinking a finding; may not all load.
std::vector<RandomScenario> shrinkCandidates(const RandomScenario& s);

}  // namespace lockstep::testing
