#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>

#include "apps/commands.hpp"
#include "apps/options.hpp"
#include "core/base/suggest.hpp"
#include "maps/generator.hpp"
#include "maps/kiva.hpp"
#include "maps/map_loader.hpp"
#include "render/map_image.hpp"

namespace lockstep::apps {

const char* const kMapHelp = R"(usage: lockstep map info FILE [--cell-size S]
       lockstep map show FILE --out MAP.png [--cell PIXELS] [--no-labels] [--cell-size S]

info  prints the size, regions, connected components and bounding box of a map.
show  draws the map with region names (where they fit) to a PNG file.

FILE is any map lockstep reads: a grid YAML, a ROS map_server YAML, a MovingAI .map or a MAPD
warehouse map. --cell-size S cuts a ROS map_server image into cells of S metres instead of its
cell_size (a whole number of pixels). Exit status 0, or 2 for a bad map
(FILE:LINE:COLUMN: error: ...).
)";

const char* const kGenerateHelp =
    R"(usage: lockstep generate --map FILE --robots N --objects K [--mix] [--seed S] [--out FILE]

Writes a random scenario in the contract format: robots and objects start in the largest
connected component; object j is the task of robot j mod N (F in(o, R)); with --mix, tasks are
also sequencing (F (in(o, R) & F at(A))) and until (!in(o, A) U in(o, R)) specs; robots without
an object visit a region. Same map, options and seed: the same scenario. Without --out the
scenario goes to standard output and refers to the map by the path given.
)";

const char* const kImportKivaHelp =
    R"(usage: lockstep import-kiva MAP TASKS [--tasks K] [--out FILE]

Turns the first K tasks (default 10) of a MAPD benchmark task file into a scenario on its
warehouse map: one object per task at its pickup endpoint, every agent at its parking cell,
task i given to robot i mod agents as F in(t_i, e_delivery). Endpoints are named e0, e1, ...
and parking cells park0, park1, ... in row-major order. Release times are ignored.
)";

namespace {

// How a scenario written to `out` refers to `map`: relative to the scenario's folder.
std::string mapReference(const std::filesystem::path& map,
                         const std::optional<std::filesystem::path>& out) {
  if (!out) return map.string();
  const auto base = std::filesystem::absolute(*out).parent_path();
  return std::filesystem::relative(std::filesystem::absolute(map), base).string();
}

ExitCode writeOutput(const std::string& text, const std::optional<std::filesystem::path>& out) {
  if (!out) {
    std::cout << text;
    return ExitCode::Success;
  }
  errno = 0;
  std::ofstream f(*out, std::ios::binary);
  if (!f || !(f << text)) return inputError("cannot write " + out->string() + systemReason());
  std::cerr << "wrote " << out->string() << "\n";
  return ExitCode::Success;
}

ExitCode mapInfo(const std::string& file, std::optional<double> cellSize) {
  const core::Workspace ws = maps::loadMap(file, cellSize);
  const auto comp = ws.components();
  std::vector<std::size_t> sizes;
  for (auto c : comp) {
    if (c >= sizes.size()) sizes.resize(c + 1, 0);
    ++sizes[c];
  }
  std::size_t aliases = 0;
  for (std::size_t i = 0; i < ws.regionCount(); ++i) {
    const auto r = core::RegionId::fromIndex(i);
    if (ws.regionName(r) != ws.defaultName(ws.cellOf(r))) ++aliases;
  }
  const core::Box b = ws.bounds();
  std::printf("map %s\n", ws.name().c_str());
  std::printf("grid        %d rows x %d columns, cell %g m\n", ws.rows(), ws.cols(), ws.cellSize());
  std::printf(
      "regions     %zu free cells (%zu named by alias), %zu blocked\n", ws.regionCount(), aliases,
      static_cast<std::size_t>(ws.rows()) * static_cast<std::size_t>(ws.cols()) - ws.regionCount());
  std::printf("components  %zu (largest %zu regions)\n", sizes.size(),
              sizes.empty() ? std::size_t{0} : *std::max_element(sizes.begin(), sizes.end()));
  std::printf("bounds      x [%g, %g] m, y [%g, %g] m\n", b.minX, b.maxX, b.minY, b.maxY);
  return ExitCode::Success;
}

ExitCode mapShow(const std::string& file, std::optional<double> cellSize,
                 const std::filesystem::path& out, const render::MapImageDef& def) {
  const render::Image img = render::drawMap(maps::loadMap(file, cellSize), def);
  if (!render::writePng(out, img)) return inputError("cannot write " + out.string());
  std::cerr << "wrote " << out.string() << " (" << img.width << "x" << img.height << ")\n";
  return ExitCode::Success;
}

}  // namespace

ExitCode runMap(const std::vector<std::string>& args) {
  if (args.empty()) return usageError("map needs a subcommand: info or show", kMapHelp);
  if (args[0] == "-h" || args[0] == "--help") {
    std::cout << kMapHelp;
    return ExitCode::Success;
  }
  const std::string& sub = args[0];
  if (sub != "info" && sub != "show") {
    core::NameSuggestion suggestion(sub);
    for (const char* s : {"info", "show"}) suggestion.consider(s);
    return usageError("unknown map subcommand '" + sub + "'" +
                          (suggestion.best() ? "; did you mean " + *suggestion.best() + "?"
                                             : std::string(" (expected info or show)")),
                      kMapHelp);
  }
  std::string file;
  std::optional<std::filesystem::path> out;
  render::MapImageDef def = render::defaultMapImageDef();
  std::optional<double> cellSize;
  const OptionParser parser(
      kMapHelp,
      {
          textOption("--out", out),
          integerOption("--cell", 2, 512, "a pixel count from 2 to 512", QuoteValue::No,
                        [&def](long long n) { def.cellPixels = static_cast<int>(n); }),
          flagOption("--no-labels", [&def] { def.labels = false; }),
          numberOption("--cell-size", 1e-6, "metres (a positive number)",
                       [&cellSize](double s) { cellSize = s; }),
      },
      [&file](const std::string& arg) -> std::string {
        if (!file.empty()) return "more than one map given";
        file = arg;
        return {};
      });
  if (const auto stop = parser.parse({args.begin() + 1, args.end()})) return *stop;
  if (file.empty()) return usageError("map " + sub + " needs a FILE", kMapHelp);
  if (sub == "show" && !out) return usageError("map show needs --out FILE.png", kMapHelp);
  try {
    return sub == "info" ? mapInfo(file, cellSize) : mapShow(file, cellSize, *out, def);
  } catch (const maps::LoadError& e) {
    return loadFailure(e);
  }
}

ExitCode runGenerate(const std::vector<std::string>& args) {
  std::string map;
  std::optional<std::filesystem::path> out;
  maps::GenerateOptions opt = maps::defaultGenerateOptions();
  bool haveRobots = false, haveObjects = false;
  const OptionParser parser(
      kGenerateHelp,
      {
          textOption("--map", map),
          textOption("--out", out),
          flagOption("--mix", opt.mix),
          integerOption("--robots", 1, 1000, "a count from 1 to 1000", QuoteValue::No,
                        [&](long long n) {
                          opt.robots = static_cast<std::size_t>(n);
                          haveRobots = true;
                        }),
          integerOption("--objects", 0, 100000, "a count from 0 to 100000", QuoteValue::No,
                        [&](long long n) {
                          opt.objects = static_cast<std::size_t>(n);
                          haveObjects = true;
                        }),
          integerOption("--seed", 0, std::numeric_limits<long long>::max(),
                        "a non-negative integer", QuoteValue::No,
                        [&opt](long long n) { opt.seed = static_cast<std::uint64_t>(n); }),
      });
  if (const auto stop = parser.parse(args)) return *stop;
  if (map.empty() || !haveRobots || !haveObjects)
    return usageError("generate needs --map, --robots and --objects", kGenerateHelp);
  try {
    const core::Workspace ws = maps::loadMap(map);
    return writeOutput(maps::generateScenario(ws, mapReference(map, out), opt), out);
  } catch (const maps::LoadError& e) {
    return loadFailure(e);
  }
}

ExitCode runImportKiva(const std::vector<std::string>& args) {
  std::vector<std::string> files;
  std::optional<std::filesystem::path> out;
  std::size_t k = 10;
  const OptionParser parser(
      kImportKivaHelp,
      {
          textOption("--out", out),
          integerOption("--tasks", 0, std::numeric_limits<long long>::max(), "a non-negative count",
                        QuoteValue::No, [&k](long long n) { k = static_cast<std::size_t>(n); }),
      },
      [&files](const std::string& arg) {
        files.push_back(arg);
        return std::string();
      });
  if (const auto stop = parser.parse(args)) return *stop;
  if (files.size() != 2)
    return usageError("import-kiva needs a MAP and a TASKS file", kImportKivaHelp);
  try {
    return writeOutput(maps::kivaScenario(files[0], files[1], k, mapReference(files[0], out)), out);
  } catch (const maps::LoadError& e) {
    return loadFailure(e);
  }
}

}  // namespace lockstep::apps
