#include "maps/map_server.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include <stb_image.h>

namespace lockstep::maps::detail {
namespace {

// A grey image (one byte per pixel, rows from the top) and how map_server reads it.
struct OccupancyImage {
  const unsigned char* pixels;
  long long width, height;
  bool negate;
  double freeThreshold;

  [[nodiscard]] bool free(long long x, long long y) const {
    const double v = pixels[y * width + x] / 255.0;
    const double p = negate ? v : 1.0 - v;
    return p < freeThreshold;
  }
};

// The grid of cells of k x k pixels, cut from the lower-left corner: a cell is free when every
// pixel in it is. Adds the number of free cells to `freeCells`.
std::vector<std::vector<bool>> cutCells(const OccupancyImage& img, long long k,
                                        std::size_t& freeCells) {
  const long long cols = img.width / k, rows = img.height / k;
  std::vector<std::vector<bool>> grid(static_cast<std::size_t>(rows),
                                      std::vector<bool>(static_cast<std::size_t>(cols)));
  for (long long r = 0; r < rows; ++r) {
    const long long y0 = img.height - (rows - r) * k;
    for (long long c = 0; c < cols; ++c) {
      bool free = true;
      for (long long y = y0; y < y0 + k && free; ++y)
        for (long long x = c * k; x < (c + 1) * k && free; ++x) free = img.free(x, y);
      grid[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = free;
      if (free) ++freeCells;
    }
  }
  return grid;
}

std::string metres(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", m);
  return buf;
}

// "image 'X' has no free cell of S m", and a smaller cell size (a whole number of pixels) that
// has free cells, with their number: the largest whose free cells cover at least half of the
// free pixels, else the largest with any free cell.
std::string noFreeCell(const OccupancyImage& img, const std::string& image, long long k,
                       double resolution) {
  std::string msg = "image '" + image + "' has no free cell of " +
                    metres(static_cast<double>(k) * resolution) + " m";
  std::size_t freePixels = 0;
  for (long long y = 0; y < img.height; ++y)
    for (long long x = 0; x < img.width; ++x) freePixels += img.free(x, y) ? 1 : 0;
  if (freePixels == 0) return msg + " at any cell size (no free pixel)";
  long long best = 0;
  std::size_t bestCount = 0;
  for (long long smaller = k - 1; smaller >= 1; --smaller) {
    std::size_t count = 0;
    cutCells(img, smaller, count);
    if (count == 0) continue;
    if (best == 0) {
      best = smaller;
      bestCount = count;
    }
    if (2 * count * static_cast<std::size_t>(smaller * smaller) >= freePixels) {
      best = smaller;
      bestCount = count;
      break;
    }
  }
  const std::string size = metres(static_cast<double>(best) * resolution);
  return msg + "; cells of " + size + " m have " + std::to_string(bestCount) +
         " free (cell_size: " + size + ", or --cell-size " + size + " for map info)";
}

}  // namespace

core::Workspace workspaceFromMapServer(const YamlSource& src, const YAML::Node& map,
                                       const std::filesystem::path& baseDir,
                                       const std::string& defaultName,
                                       std::optional<double> cellSizeOverride) {
  src.checkMapping(map, "the map_server map",
                   {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh",
                    "mode", "cell_size", "name"});
  std::string name = defaultName;
  if (auto n = YamlSource::get(map, "name"); n.IsDefined()) name = src.scalar(n, "a map name");

  const YAML::Node imageNode = YamlSource::get(map, "image");
  const std::string image = src.scalar(imageNode, "an image file name");
  const YAML::Node resNode = YamlSource::get(map, "resolution");
  if (!resNode.IsDefined()) src.fail(map, "the map_server map has no 'resolution'");
  const double resolution = src.positive(resNode, "resolution");

  double cellSize = 1.0;
  const YAML::Node cellNode = YamlSource::get(map, "cell_size");
  if (cellNode.IsDefined()) cellSize = src.positive(cellNode, "cell_size");
  if (cellSizeOverride) cellSize = *cellSizeOverride;
  const double ratio = cellSize / resolution;
  const long long k = std::llround(ratio);
  if (k < 1 || std::fabs(ratio - static_cast<double>(k)) > 1e-6 * ratio) {
    if (cellSizeOverride)
      src.fail(resNode, "the cell size " + metres(cellSize) +
                            " m is not a whole number of pixels of " + metres(resolution) + " m");
    src.fail(cellNode.IsDefined() ? cellNode : resNode,
             "cell_size (" + std::to_string(cellSize) + " m) must be a whole number of pixels of " +
                 std::to_string(resolution) + " m");
  }

  double ox = 0, oy = 0;
  if (auto o = YamlSource::get(map, "origin"); o.IsDefined()) {
    if (!o.IsSequence() || o.size() != 3) src.fail(o, "origin must be [x, y, yaw]");
    ox = src.number(o[0], "origin x");
    oy = src.number(o[1], "origin y");
    if (std::fabs(src.number(o[2], "origin yaw")) > 1e-9)
      src.fail(o[2], "rotated map origins (yaw != 0) are not supported");
  }
  bool negate = false;
  if (auto n = YamlSource::get(map, "negate"); n.IsDefined()) {
    const long long v = src.integer(n, "negate (0 or 1)");
    if (v != 0 && v != 1) src.fail(n, "negate must be 0 or 1");
    negate = v == 1;
  }
  auto threshold = [&](const char* key, double fallback) {
    const YAML::Node t = YamlSource::get(map, key);
    if (!t.IsDefined()) return fallback;
    const double v = src.number(t, key);
    if (v < 0.0 || v > 1.0)
      src.fail(t, std::string(key) + " must lie in [0, 1], not " + t.Scalar());
    return v;
  };
  const double occupied = threshold("occupied_thresh", 0.65);
  const double freeT = threshold("free_thresh", 0.196);
  if (!(freeT < occupied))
    src.fail(
        YamlSource::get(map, "free_thresh").IsDefined() ? YamlSource::get(map, "free_thresh") : map,
        "free_thresh must be below occupied_thresh");
  if (auto m = YamlSource::get(map, "mode"); m.IsDefined()) {
    const std::string mode = src.scalar(m, "a mode");
    if (mode != "trinary" && mode != "scale")
      src.fail(m, "mode '" + mode + "' is not supported (trinary or scale)");
  }

  const std::filesystem::path file =
      std::filesystem::path(image).is_absolute() ? std::filesystem::path(image) : baseDir / image;
  int w = 0, h = 0, channels = 0;
  constexpr long long kMaxPixels = 1ll << 27;
  if (stbi_info(file.string().c_str(), &w, &h, &channels) &&
      static_cast<long long>(w) * static_cast<long long>(h) > kMaxPixels)
    src.fail(imageNode, "image '" + image + "' is too large (" + std::to_string(w) + "x" +
                            std::to_string(h) + " pixels, at most " + std::to_string(kMaxPixels) +
                            ")");
  std::unique_ptr<unsigned char, void (*)(void*)> pixels(
      stbi_load(file.string().c_str(), &w, &h, &channels, 1), stbi_image_free);
  if (!pixels) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec))
      src.fail(imageNode, "image '" + image + "' not found (looked for " +
                              file.lexically_normal().string() + ")");
    src.fail(imageNode, "cannot read image '" + image + "': " + std::string(stbi_failure_reason()));
  }
  const long long cols = w / k, rows = h / k;
  if (cols < 1 || rows < 1)
    src.fail(imageNode, "image '" + image + "' (" + std::to_string(w) + "x" + std::to_string(h) +
                            " pixels) is smaller than one cell of " + std::to_string(k) +
                            " pixels");

  const OccupancyImage img{pixels.get(), w, h, negate, freeT};
  std::size_t freeCells = 0;
  std::vector<std::vector<bool>> grid = cutCells(img, k, freeCells);
  if (freeCells == 0) src.fail(imageNode, noFreeCell(img, image, k, resolution));
  return core::Workspace(std::move(name), std::move(grid), cellSize, {}, {ox, oy});
}

}  // namespace lockstep::maps::detail
