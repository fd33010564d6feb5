#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/model/workspace.hpp"

namespace lockstep::render {

/// An 8-bit RGB image, rows from the top.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3 bytes
};

/// How `drawMap` draws.
struct MapImageDef {
  int cellPixels = 0;  ///< side of a cell in pixels; 0 picks one from the map size (8..48)
  bool labels = true;  ///< region names, where they fit inside their cell
};

/// Default drawing: automatic cell size, labels on.
inline MapImageDef defaultMapImageDef() {
  return {};
}

/// Draws a workspace like the thesis' figures, in software (no GL context needed): free
/// regions light with thin grid lines, walls and shelves dark, each region's name in its cell.
Image drawMap(const core::Workspace& ws, const MapImageDef& def = defaultMapImageDef());

/// Writes a PNG; false when the file cannot be written. `fast` trades size for speed (no row
/// filter, light compression), for video frames.
bool writePng(const std::filesystem::path& file, const Image& image, bool fast = false);

}  // namespace lockstep::render
