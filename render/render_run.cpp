#include "render/render_run.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <mutex>
#include <thread>

#include "render/video.hpp"

namespace lockstep::render {
namespace {

std::filesystem::path numbered(const std::filesystem::path& dir, const char* stem, std::size_t k,
                               int digits) {
  char name[64];
  std::snprintf(name, sizeof name, "%s-%0*zu.png", stem, digits, k);
  return dir / name;
}

// Nearest-neighbour copy of `src` scaled into `dst` at (x0, y0) with size w x h.
void blit(const Image& src, Image& dst, int x0, int y0, int w, int h) {
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int sx = x * src.width / w, sy = y * src.height / h;
      const std::uint8_t* s = src.rgb.data() + (static_cast<std::size_t>(sy) * src.width + sx) * 3;
      std::uint8_t* d =
          dst.rgb.data() + (static_cast<std::size_t>(y0 + y) * dst.width + (x0 + x)) * 3;
      d[0] = s[0];
      d[1] = s[1];
      d[2] = s[2];
    }
}

// Writes PNG files on worker threads while the frames are being rendered: PNG compression
// costs several times more than drawing a frame. At most 2 frames per worker wait in line.
class PngWriters {
 public:
  PngWriters() {
    const unsigned n = std::max(1u, std::thread::hardware_concurrency());
    for (unsigned i = 0; i < n; ++i) workers_.emplace_back([this] { work(); });
  }
  ~PngWriters() { finish(); }
  void add(std::filesystem::path file, const Image& image) {
    std::unique_lock lock(mutex_);
    room_.wait(lock, [&] { return jobs_.size() < 2 * workers_.size(); });
    jobs_.push_back({std::move(file), image});
    ready_.notify_one();
  }
  /// Waits for every file; false when one could not be written.
  bool finish() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    ready_.notify_all();
    for (std::thread& t : workers_)
      if (t.joinable()) t.join();
    return !failed_;
  }

 private:
  void work() {
    for (;;) {
      std::pair<std::filesystem::path, Image> job;
      {
        std::unique_lock lock(mutex_);
        ready_.wait(lock, [&] { return done_ || !jobs_.empty(); });
        if (jobs_.empty()) return;
        job = std::move(jobs_.front());
        jobs_.pop_front();
        room_.notify_one();
      }
      if (!writePng(job.first, job.second, true)) failed_ = true;
    }
  }
  std::mutex mutex_;
  std::condition_variable ready_, room_;
  std::deque<std::pair<std::filesystem::path, Image>> jobs_;
  std::vector<std::thread> workers_;
  bool done_ = false;
  std::atomic<bool> failed_{false};
};

}  // namespace

RenderReport renderRun(const core::Problem& problem, const std::vector<core::Event>& events,
                       const RenderDef& def) {
  const Timeline timeline(problem, events, def.timeline);
  return renderRun(problem, timeline, def);
}

RenderReport renderRun(const core::Problem& problem, const Motion& timeline, const RenderDef& def) {
  const auto t0 = std::chrono::steady_clock::now();
  RenderReport rep;
  std::string why;
  auto ctx = createGlContext(def.width, def.height, def.backend, &why);
  if (!ctx) {
    rep.error = why;
    return rep;
  }
  rep.backend = ctx->name();
  std::error_code ec;
  const std::filesystem::path frameDir = def.outDir / "frames";
  std::filesystem::create_directories(def.frames ? frameDir : def.outDir, ec);
  if (!ec && def.video && def.video->has_parent_path())
    std::filesystem::create_directories(def.video->parent_path(), ec);
  if (ec) {
    rep.error = "cannot create the output folders: " + ec.message();
    return rep;
  }
  std::unique_ptr<VideoWriter> video;
  if (def.video) {
    video = VideoWriter::open(*def.video, def.width, def.height, def.fps, &why);
    if (!video) {
      rep.error = why;
      return rep;
    }
  }
  Scene scene(problem, def.width, def.height, def.scene);
  Image frame;
  PngWriters pngs;
  // One more second at the end, so the last state can be seen.
  const std::size_t count =
      static_cast<std::size_t>(std::ceil((timeline.duration() + 1.0) * def.fps)) + 1;
  for (std::size_t i = 0; i < count; ++i) {
    scene.drawFrame(*ctx, timeline.at(static_cast<double>(i) / def.fps));
    if (def.frames) {
      ctx->read(frame);
      pngs.add(numbered(frameDir, "frame", i, 5), frame);
    }
    if (video && !video->write(ctx->finish())) {
      rep.error = "ffmpeg stopped taking frames";
      return rep;
    }
    ++rep.frames;
    if (def.progress) def.progress(static_cast<double>(i + 1) / static_cast<double>(count));
  }
  if (!pngs.finish()) {
    rep.error = "cannot write the frames in " + frameDir.string();
    return rep;
  }
  if (video && !video->close(&why)) {
    rep.error = why;
    return rep;
  }
  if (def.figures) {
    const std::filesystem::path figDir = def.outDir / "figures";
    std::filesystem::create_directories(figDir, ec);
    const std::size_t steps = timeline.eventCount() + 1;
    const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(steps))));
    const int rows = static_cast<int>((steps + static_cast<std::size_t>(cols) - 1) / cols);
    const int thumbW = std::max(1, std::min(def.width / 2, 2400 / cols));
    const int thumbH = std::max(1, thumbW * def.height / def.width);
    Image sheet;
    sheet.width = cols * (thumbW + 4) + 4;
    sheet.height = rows * (thumbH + 4) + 4;
    sheet.rgb.assign(static_cast<std::size_t>(sheet.width) * sheet.height * 3, 255);
    for (std::size_t k = 0; k < steps; ++k) {
      scene.drawFrame(*ctx, timeline.afterEvents(k));
      ctx->read(frame);
      if (!writePng(numbered(figDir, "step", k, 3), frame, true)) {
        rep.error = "cannot write the figures in " + figDir.string();
        return rep;
      }
      const int c = static_cast<int>(k) % cols, r = static_cast<int>(k) / cols;
      blit(frame, sheet, 4 + c * (thumbW + 4), 4 + r * (thumbH + 4), thumbW, thumbH);
      ++rep.figures;
    }
    if (!writePng(figDir / "contact-sheet.png", sheet)) {
      rep.error = "cannot write the contact sheet";
      return rep;
    }
  }
  rep.ok = true;
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

}  // namespace lockstep::render
