#include "render/video.hpp"

#include <unistd.h>
#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace lockstep::render {
namespace {

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

}  // namespace

std::filesystem::path findOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return {};
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::filesystem::path p = std::filesystem::path(dir) / program;
    if (::access(p.c_str(), X_OK) == 0) return p;
  }
  return {};
}

std::unique_ptr<VideoWriter> VideoWriter::open(const std::filesystem::path& file, int width,
                                               int height, int fps, std::string* why) {
  const std::filesystem::path ffmpeg = findOnPath("ffmpeg");
  if (ffmpeg.empty()) {
    if (why) *why = "ffmpeg is not installed (apt-get install ffmpeg); PNG frames still work";
    return nullptr;
  }
  const std::string cmd =
      shellQuote(ffmpeg.string()) + " -loglevel error -y -f rawvideo -pix_fmt rgba -s " +
      std::to_string(width) + "x" + std::to_string(height) + " -r " + std::to_string(fps) +
      " -i - -vf " + shellQuote("pad=ceil(iw/2)*2:ceil(ih/2)*2") +
      " -c:v libx264 -preset veryfast -crf 18 -tune animation"
      " -pix_fmt yuv420p -movflags +faststart " +
      shellQuote(file.string());
  std::FILE* pipe = ::popen(cmd.c_str(), "w");
  if (!pipe) {
    if (why) *why = "cannot start ffmpeg";
    return nullptr;
  }
  return std::make_unique<VideoWriter>(Key{}, pipe, width, height);
}

namespace {
constexpr std::size_t kQueuedFrames = 3;  // enough to ride out ffmpeg's uneven reads
}  // namespace

VideoWriter::VideoWriter(Key, std::FILE* pipe, int width, int height)
    : pipe_(pipe), width_(width), height_(height), writer_([this] { pipeFrames(); }) {}

VideoWriter::~VideoWriter() {
  drain();
  if (pipe_) ::pclose(pipe_);
}

void VideoWriter::pipeFrames() {
  for (;;) {
    std::vector<std::uint8_t> frame;
    {
      std::unique_lock lock(mutex_);
      queued_.wait(lock, [&] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;
      frame = std::move(queue_.front());
      queue_.pop_front();
    }
    const bool ok = std::fwrite(frame.data(), 1, frame.size(), pipe_) == frame.size();
    std::lock_guard lock(mutex_);
    if (!ok) broken_ = true;
    spare_.push_back(std::move(frame));
    room_.notify_one();
  }
}

void VideoWriter::drain() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  queued_.notify_one();
  if (writer_.joinable()) writer_.join();
}

bool VideoWriter::write(const std::uint8_t* rgbaTopDown) {
  const std::size_t bytes = static_cast<std::size_t>(width_) * height_ * 4;
  return write([&](std::uint8_t* frame) { std::copy(rgbaTopDown, rgbaTopDown + bytes, frame); });
}

bool VideoWriter::write(const std::function<void(std::uint8_t*)>& fill) {
  if (!pipe_) return false;
  std::vector<std::uint8_t> frame;
  {
    std::unique_lock lock(mutex_);
    room_.wait(lock, [&] { return broken_ || queue_.size() < kQueuedFrames; });
    if (broken_) return false;
    if (!spare_.empty()) {
      frame = std::move(spare_.back());
      spare_.pop_back();
    }
  }
  frame.resize(static_cast<std::size_t>(width_) * height_ * 4);  // a spare one has that size
  fill(frame.data());
  {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(frame));
  }
  queued_.notify_one();
  return true;
}

bool VideoWriter::close(std::string* why) {
  if (!pipe_) return false;
  drain();
  const bool broken = broken_;
  const int status = ::pclose(pipe_);
  pipe_ = nullptr;
  if (broken && status == 0) {
    if (why) *why = "ffmpeg stopped taking frames";
    return false;
  }
  if (status != 0) {
    if (why) *why = "ffmpeg failed (exit status " + std::to_string(status) + ")";
    return false;
  }
  return true;
}

}  // namespace lockstep::render
