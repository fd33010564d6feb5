#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "apps/commands.hpp"
#include "maps/generator.hpp"
#include "maps/kiva.hpp"
#include "maps/map_loader.hpp"
#include "render/map_image.hpp"

namespace lockstep::apps {

const char* const kMapHelp = R"(usage: lockstep map info FILE
       lockstep map show FILE --out MAP.png [--cell PIXELS] [--no-labels]

info  prints the size, regions, connected components and bounding box of a map.
show  draws the map with region names (where they fit) to a PNG file.

FILE is any map lockstep reads: a grid YAML, a ROS map_server YAML, a MovingAI .map or a MAPD
warehouse map. Exit status 0, or 2 for a bad map (FILE:LINE:COLUMN: error: ...).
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

int usageError(const std::string& msg, const char* help) {
  std::cerr << "lockstep: error: " << msg << "\n\n" << help;
  return 2;
}

std::optional<long long> parseInt(std::string_view s) {
  long long v = 0;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

namespace {

// How a scenario written to `out` refers to `map`: relative to the scenario's folder.
std::string mapReference(const std::filesystem::path& map,
                         const std::optional<std::filesystem::path>& out) {
  if (!out) return map.string();
  const auto base = std::filesystem::absolute(*out).parent_path();
  return std::filesystem::relative(std::filesystem::absolute(map), base).string();
}

int writeOutput(const std::string& text, const std::optional<std::filesystem::path>& out) {
  if (!out) {
    std::cout << text;
    return 0;
  }
  std::ofstream f(*out, std::ios::binary);
  if (!f || !(f << text)) {
    std::cerr << "lockstep: error: cannot write " << out->string() << "\n";
    return 2;
  }
  std::cerr << "wrote " << out->string() << "\n";
  return 0;
}

int mapInfo(const std::string& file) {
  const core::Workspace ws = maps::loadMap(file);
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
  return 0;
}

}  // namespace

int runMap(const std::vector<std::string>& args) {
  if (args.empty()) return usageError("map needs a subcommand: info or show", kMapHelp);
  if (args[0] == "-h" || args[0] == "--help") {
    std::cout << kMapHelp;
    return 0;
  }
  const std::string sub = args[0];
  std::string file;
  std::optional<std::filesystem::path> out;
  render::MapImageDef def = render::defaultMapImageDef();
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help") {
      std::cout << kMapHelp;
      return 0;
    } else if (a == "--out" && i + 1 < args.size()) {
      out = args[++i];
    } else if (a == "--cell" && i + 1 < args.size()) {
      auto n = parseInt(args[++i]);
      if (!n || *n < 2 || *n > 512)
        return usageError("--cell needs a pixel count from 2 to 512", kMapHelp);
      def.cellPixels = static_cast<int>(*n);
    } else if (a == "--no-labels") {
      def.labels = false;
    } else if (!a.empty() && a[0] == '-') {
      return usageError("unknown option '" + a + "'", kMapHelp);
    } else if (file.empty()) {
      file = a;
    } else {
      return usageError("more than one map given", kMapHelp);
    }
  }
  if (file.empty()) return usageError("map " + sub + " needs a FILE", kMapHelp);
  try {
    if (sub == "info") return mapInfo(file);
    if (sub == "show") {
      if (!out) return usageError("map show needs --out FILE.png", kMapHelp);
      const render::Image img = render::drawMap(maps::loadMap(file), def);
      if (!render::writePng(*out, img)) {
        std::cerr << "lockstep: error: cannot write " << out->string() << "\n";
        return 2;
      }
      std::cerr << "wrote " << out->string() << " (" << img.width << "x" << img.height << ")\n";
      return 0;
    }
  } catch (const maps::LoadError& e) {
    std::cerr << e.diagnostic().str() << "\n";
    return 2;
  }
  return usageError("unknown map subcommand '" + sub + "'", kMapHelp);
}

int runGenerate(const std::vector<std::string>& args) {
  std::string map;
  std::optional<std::filesystem::path> out;
  maps::GenerateOptions opt = maps::defaultGenerateOptions();
  bool haveRobots = false, haveObjects = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto number = [&](long long lo, long long hi) -> std::optional<long long> {
      if (i + 1 >= args.size()) return std::nullopt;
      auto n = parseInt(args[++i]);
      if (!n || *n < lo || *n > hi) return std::nullopt;
      return n;
    };
    if (a == "-h" || a == "--help") {
      std::cout << kGenerateHelp;
      return 0;
    } else if (a == "--map" && i + 1 < args.size()) {
      map = args[++i];
    } else if (a == "--out" && i + 1 < args.size()) {
      out = args[++i];
    } else if (a == "--mix") {
      opt.mix = true;
    } else if (a == "--robots") {
      auto n = number(1, 1000);
      if (!n) return usageError("--robots needs a count from 1 to 1000", kGenerateHelp);
      opt.robots = static_cast<std::size_t>(*n);
      haveRobots = true;
    } else if (a == "--objects") {
      auto n = number(0, 100000);
      if (!n) return usageError("--objects needs a count from 0 to 100000", kGenerateHelp);
      opt.objects = static_cast<std::size_t>(*n);
      haveObjects = true;
    } else if (a == "--seed") {
      auto n = number(0, std::numeric_limits<long long>::max());
      if (!n) return usageError("--seed needs a non-negative integer", kGenerateHelp);
      opt.seed = static_cast<std::uint64_t>(*n);
    } else {
      return usageError("unknown or incomplete option '" + a + "'", kGenerateHelp);
    }
  }
  if (map.empty() || !haveRobots || !haveObjects)
    return usageError("generate needs --map, --robots and --objects", kGenerateHelp);
  try {
    const core::Workspace ws = maps::loadMap(map);
    return writeOutput(maps::generateScenario(ws, mapReference(map, out), opt), out);
  } catch (const maps::LoadError& e) {
    std::cerr << e.diagnostic().str() << "\n";
    return 2;
  }
}

int runImportKiva(const std::vector<std::string>& args) {
  std::vector<std::string> files;
  std::optional<std::filesystem::path> out;
  std::size_t k = 10;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help") {
      std::cout << kImportKivaHelp;
      return 0;
    } else if (a == "--out" && i + 1 < args.size()) {
      out = args[++i];
    } else if (a == "--tasks" && i + 1 < args.size()) {
      auto n = parseInt(args[++i]);
      if (!n || *n < 0) return usageError("--tasks needs a non-negative count", kImportKivaHelp);
      k = static_cast<std::size_t>(*n);
    } else if (!a.empty() && a[0] == '-') {
      return usageError("unknown or incomplete option '" + a + "'", kImportKivaHelp);
    } else {
      files.push_back(a);
    }
  }
  if (files.size() != 2)
    return usageError("import-kiva needs a MAP and a TASKS file", kImportKivaHelp);
  try {
    return writeOutput(maps::kivaScenario(files[0], files[1], k, mapReference(files[0], out)), out);
  } catch (const maps::LoadError& e) {
    std::cerr << e.diagnostic().str() << "\n";
    return 2;
  }
}

}  // namespace lockstep::apps
