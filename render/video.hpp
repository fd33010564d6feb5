#pragma once

#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/map_image.hpp"

namespace lockstep::render {

/// Where an executable is found on PATH, or an empty path.
std::filesystem::path findOnPath(const std::string& program);

/// An MP4 (H.264, yuv420p) written by piping raw frames into `ffmpeg`: RGBA rows from the
/// top, as GlContext::finish gives them. Frames are copied into a short queue and piped by a
/// writer thread, so drawing the next frame overlaps ffmpeg's reading and encoding. Odd frame
/// sizes are padded by one pixel (yuv420p needs even sizes).
class VideoWriter {
 public:
  /// Starts ffmpeg; null (and `why`) when it is not installed or cannot start.
  static std::unique_ptr<VideoWriter> open(const std::filesystem::path& file, int width, int height,
                                           int fps, std::string* why);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Appends one frame of the size given to open: width * height RGBA pixels, top row first.
  /// Copies it and returns at once unless the queue is full; false once ffmpeg stopped taking
  /// frames.
  bool write(const std::uint8_t* rgbaTopDown);
  /// The same, the frame written in place: `fill` receives a buffer of width * height * 4
  /// bytes to fill (e.g. with GlContext::readInto), which goes to the queue as it is.
  bool write(const std::function<void(std::uint8_t*)>& fill);
  /// Pipes the frames still queued, then waits for ffmpeg; false (and `why`) when it failed.
  bool close(std::string* why);

 private:
  struct Key {
    explicit Key() = default;
  };

 public:
  /// Use open(); the key keeps construction inside the class.
  VideoWriter(Key, std::FILE* pipe, int width, int height);

 private:
  void pipeFrames();
  /// Stops the writer thread after the queued frames.
  void drain();

  std::FILE* pipe_;
  int width_, height_;
  std::mutex mutex_;
  std::condition_variable queued_, room_;
  std::deque<std::vector<std::uint8_t>> queue_;   // frames waiting for the pipe
  std::vector<std::vector<std::uint8_t>> spare_;  // buffers to reuse
  bool closing_ = false;
  bool broken_ = false;  // a write to ffmpeg failed
  std::thread writer_;
};

}  // namespace lockstep::render
