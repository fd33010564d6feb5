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
#include <tuple>

#include "render/figures.hpp"
#include "render/font.hpp"
#include "render/run_notes.hpp"
#include "render/video.hpp"

namespace lockstep::render {
namespace {

std::filesystem::path numbered(const std::filesystem::path& dir, const char* stem, std::size_t k,
                               int digits) {
  char name[64];
  std::snprintf(name, sizeof name, "%s-%0*zu.png", stem, digits, k);
  return dir / name;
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
  if (!Font::system(&why)) {
    rep.error = why;
    return rep;
  }
  int width = def.width, height = def.height;
  if (width <= 0 || height <= 0) std::tie(width, height) = autoFrameSize(problem, def.scene);
  rep.width = width;
  rep.height = height;
  auto ctx = createGlContext(width, height, def.backend, &why);
  if (!ctx) {
    rep.error = why;
    return rep;
  }
  rep.backend = ctx->name();
  const bool frames = def.frames && !def.outDir.empty();
  std::error_code ec;
  const std::filesystem::path frameDir = def.outDir / "frames";
  if (frames) std::filesystem::create_directories(frameDir, ec);
  if (!ec && def.video && def.video->has_parent_path())
    std::filesystem::create_directories(def.video->parent_path(), ec);
  if (ec) {
    rep.error = "cannot create the output folders: " + ec.message();
    return rep;
  }
  std::unique_ptr<VideoWriter> video;
  if (def.video) {
    video = VideoWriter::open(*def.video, width, height, def.fps, &why);
    if (!video) {
      rep.error = why;
      return rep;
    }
  }
  Scene scene(problem, width, height, def.scene);
  const RunNotes notes(problem, timeline.events(), timeline.eventTimes(), def.eventLaps,
                       def.cycles);
  Trails trails(problem.robots.size(), def.scene.trailSeconds,
                std::max(0.2, def.scene.trailSeconds / 25));
  Image frame;
  PngWriters pngs;
  // One more second of video at the end, so the last state can be seen.
  const double speed = def.speed > 0 ? def.speed : 1.0;
  const std::size_t count =
      !frames && !video
          ? 0  // only figures: no frame is needed
          : static_cast<std::size_t>(std::ceil((timeline.duration() / speed + 1.0) * def.fps)) + 1;
  SceneState before;
  for (std::size_t i = 0; i < count; ++i) {
    SceneState s = timeline.at(static_cast<double>(i) * speed / def.fps);
    notes.annotate(s, i == 0 ? nullptr : &before);
    trails.add(s);
    trails.fill(s);
    scene.drawFrame(*ctx, s);
    before = std::move(s);
    if (frames) {
      ctx->read(frame);
      pngs.add(numbered(frameDir, "frame", i, 5), frame);
    }
    if (video && !video->write([&](std::uint8_t* rgba) { ctx->readInto(rgba); })) {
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
    const int n = writeFigures(problem, timeline, notes, scene, *ctx, def, &why);
    if (n < 0) {
      rep.error = why;
      return rep;
    }
    rep.figures = static_cast<std::size_t>(n);
  }
  rep.ok = true;
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

}  // namespace lockstep::render
