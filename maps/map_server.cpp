#include "maps/map_server.hpp"

#include <cmath>
#include <memory>

#include <stb_image.h>

namespace lockstep::maps::detail {

core::Workspace workspaceFromMapServer(const YamlSource& src, const YAML::Node& map,
                                       const std::filesystem::path& baseDir,
                                       const std::string& defaultName) {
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
  const double ratio = cellSize / resolution;
  const long long k = std::llround(ratio);
  if (k < 1 || std::fabs(ratio - static_cast<double>(k)) > 1e-6 * ratio)
    src.fail(cellNode.IsDefined() ? cellNode : resNode,
             "cell_size (" + std::to_string(cellSize) + " m) must be a whole number of pixels of " +
                 std::to_string(resolution) + " m");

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

  auto pixelFree = [&](long long x, long long y) {
    const double v = pixels.get()[y * w + x] / 255.0;
    const double p = negate ? v : 1.0 - v;
    return p < freeT;
  };
  std::vector<std::vector<bool>> grid(static_cast<std::size_t>(rows),
                                      std::vector<bool>(static_cast<std::size_t>(cols)));
  bool anyFree = false;
  for (long long r = 0; r < rows; ++r) {
    const long long y0 = h - (rows - r) * k;  // cells are cut from the lower-left corner
    for (long long c = 0; c < cols; ++c) {
      bool free = true;
      for (long long y = y0; y < y0 + k && free; ++y)
        for (long long x = c * k; x < (c + 1) * k && free; ++x) free = pixelFree(x, y);
      grid[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = free;
      anyFree = anyFree || free;
    }
  }
  if (!anyFree)
    src.fail(imageNode,
             "image '" + image + "' has no free cell of " + std::to_string(cellSize) + " m");
  return core::Workspace(std::move(name), std::move(grid), cellSize, {}, {ox, oy});
}

}  // namespace lockstep::maps::detail
