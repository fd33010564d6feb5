#pragma once

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "render/map_image.hpp"

namespace lockstep::render {

/// Where an executable is found on PATH, or an empty path.
std::filesystem::path findOnPath(const std::string& program);

/// An MP4 (H.264, yuv420p) written by piping raw frames into `ffmpeg`: RGBA rows from the
/// top, as GlContext::finish gives them. Odd frame sizes
/// are padded by one pixel (yuv420p needs even sizes).
class VideoWriter {
 public:
  /// Starts ffmpeg; null (and `why`) when it is not installed or cannot start.
  static std::unique_ptr<VideoWriter> open(const std::filesystem::path& file, int width, int height,
                                           int fps, std::string* why);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Appends one frame of the size given to open: width * height RGBA pixels, top row first.
  bool write(const std::uint8_t* rgbaTopDown);
  /// Waits for ffmpeg; false (and `why`) when it failed.
  bool close(std::string* why);

 private:
  struct Key {
    explicit Key() = default;
  };

 public:
  /// Use open(); the key keeps construction inside the class.
  VideoWriter(Key, std::FILE* pipe, int width, int height)
      : pipe_(pipe), width_(width), height_(height) {}

 private:
  std::FILE* pipe_;
  int width_, height_;
};

}  // namespace lockstep::render
