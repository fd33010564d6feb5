// Fuzzes the ROS map_server loader's image path: the input (after two option bytes) is written
// as the occupancy image and loaded with a varying resolution, cell size and negate flag.
// Any input must load or raise maps::LoadError, never crash.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <stb_image.h>

#include "maps/map_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lockstep;
  if (size < 2 || size > 1 << 16) return 0;
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("lockstep-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  {
    std::ofstream img(dir / "img", std::ios::binary);
    img.write(reinterpret_cast<const char*>(data + 2), static_cast<std::streamsize>(size - 2));
  }
  // Images of more than a million pixels are legal but slow under the sanitizers: skip them.
  int w = 0, h = 0, n = 0;
  if (stbi_info((dir / "img").string().c_str(), &w, &h, &n) &&
      static_cast<long long>(w) * h > (1 << 20))
    return 0;
  const int k = 1 + data[0] % 4;
  const std::string yaml = "image: img\nresolution: 0.25\ncell_size: " + std::to_string(0.25 * k) +
                           "\nnegate: " + std::to_string(data[1] & 1) + "\n";
  { std::ofstream(dir / "map.yaml") << yaml; }
  try {
    const core::Workspace ws = maps::loadMap(dir / "map.yaml");
    if (ws.regionCount() == 0) std::abort();
  } catch (const maps::LoadError& e) {
    if (e.diagnostic().line < 1 || e.diagnostic().column < 1) std::abort();
  }
  return 0;
}
