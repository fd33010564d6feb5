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
  bool labels = true;  ///< region names, placed as in the frames (DejaVu Sans, no overlaps)
};

/// Default drawing: automatic cell size, labels on.
inline MapImageDef defaultMapImageDef() {
  return {};
}

/// Draws a workspace like the thesis' figures, in software (no GL context needed): free
/// regions light with thin grid lines, walls and shelves dark, region names in DejaVu Sans by
/// the frames' rules (named regions first, `p123` names only where they fit; no labels when
/// the font is missing).
Image drawMap(const core::Workspace& ws, const MapImageDef& def = defaultMapImageDef());

/// Writes a PNG; false when the file cannot be written. `fast` trades size for speed (no row
/// filter, light compression), for video frames.
bool writePng(const std::filesystem::path& file, const Image& image, bool fast = false);

}  // namespace lockstep::render
