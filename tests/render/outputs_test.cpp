// What renderRun writes: time-lapse videos, SVG figures, contact sheets.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>

#include <stb_image.h>

#include "render/image_ops.hpp"
#include "render/render_run.hpp"
#include "render/scene.hpp"
#include "render/video.hpp"
#include "tests/render/render_probe.hpp"
#include "tests/support/paths.hpp"

namespace lockstep::render {
namespace {

using core::ActionKind;
using probe::pixel;
using probe::Rgb;
using probe::scratch;

constexpr const char* kScenario = probe::kDelivery;

std::vector<core::Event> run(const core::Problem& p) {
  return probe::deliveryRun(p);
}

// Standard output of a shell command.
std::string output(const std::string& cmd) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(cmd.c_str(), "r"), ::pclose);
  std::string out;
  char buf[256];
  while (pipe && std::fgets(buf, sizeof buf, pipe.get())) out += buf;
  return out;
}

double videoSeconds(const std::filesystem::path& f) {
  return std::atof(
      output("ffprobe -v error -show_entries format=duration -of csv=p=0 '" + f.string() + "'")
          .c_str());
}

Image loadPng(const std::filesystem::path& f) {
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(f.string().c_str(), &w, &h, &n, 3);
  Image img;
  if (!data) return img;
  img.width = w;
  img.height = h;
  img.rgb.assign(data, data + static_cast<std::size_t>(w) * h * 3);
  stbi_image_free(data);
  return img;
}

TEST(RenderRun, SpeedTenGivesAVideoATenthAsLong) {
  if (findOnPath("ffmpeg").empty() || findOnPath("ffprobe").empty())
    GTEST_SKIP() << "no ffmpeg on PATH; to run it, install ffmpeg (apt-get install ffmpeg)";
  const auto p = testing::scenarioFromText(kScenario);
  TimelineDef slow;
  slow.moveSeconds = 10.0;  // the run lasts 21 s
  slow.handleSeconds = 0.5;
  const auto dir = scratch("lockstep-render-speed");
  RenderDef def;
  def.width = 160;
  def.height = 96;
  def.fps = 10;
  def.timeline = slow;
  def.video = dir / "real.mp4";
  ASSERT_TRUE(renderRun(p, run(p), def).ok);
  def.speed = 10.0;
  def.video = dir / "fast.mp4";
  const RenderReport fast = renderRun(p, run(p), def);
  ASSERT_TRUE(fast.ok) << fast.error;
  EXPECT_FALSE(std::filesystem::exists(dir / "frames")) << "no PNG frames without outDir";
  // Each video ends with one more second showing the last state.
  const double real = videoSeconds(dir / "real.mp4") - 1.0;
  const double lapse = videoSeconds(dir / "fast.mp4") - 1.0;
  EXPECT_NEAR(real, 21.0, 0.25);
  EXPECT_NEAR(lapse, real / 10.0, 0.25);
}

TEST(VideoWriter, FramesArriveInOrderTopRowFirst) {
  if (findOnPath("ffmpeg").empty())
    GTEST_SKIP() << "no ffmpeg on PATH; to run it, install ffmpeg (apt-get install ffmpeg)";
  // Eight frames of 32 x 32 (more than the writer queues), each a shade of its index in its
  // top half and white below; decoded back, they come out in order and the right way up.
  constexpr int kW = 32, kH = 32, kFrames = 8;
  const auto dir = scratch("lockstep-video-order");
  std::filesystem::create_directories(dir);
  std::string why;
  auto video = VideoWriter::open(dir / "order.mp4", kW, kH, 4, &why);
  ASSERT_TRUE(video) << why;
  std::vector<std::uint8_t> frame(kW * kH * 4);
  for (int k = 0; k < kFrames; ++k) {
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        std::uint8_t* p = frame.data() + (y * kW + x) * 4;
        const auto v = static_cast<std::uint8_t>(y < kH / 2 ? k * 30 : 255);
        p[0] = p[1] = p[2] = v;
        p[3] = 255;
      }
    ASSERT_TRUE(video->write(frame.data()));
  }
  ASSERT_TRUE(video->close(&why)) << why;
  const auto gray = dir / "order.gray";
  ASSERT_EQ(std::system(("ffmpeg -loglevel error -i '" + (dir / "order.mp4").string() +
                         "' -f rawvideo -pix_fmt gray '" + gray.string() + "'")
                            .c_str()),
            0);
  std::ifstream in(gray, std::ios::binary);
  const std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(raw.size(), static_cast<std::size_t>(kW * kH * kFrames));
  for (int k = 0; k < kFrames; ++k) {
    const auto at = [&](int x, int y) {
      return static_cast<int>(static_cast<unsigned char>(raw[(k * kH + y) * kW + x]));
    };
    EXPECT_NEAR(at(16, 4), k * 30, 6) << "frame " << k << ", top half";
    EXPECT_NEAR(at(16, 28), 255, 6) << "frame " << k << ", bottom half";
  }
}

TEST(Figures, SvgFiguresParseAndRenderLikeThePngFigures) {
  if (findOnPath("rsvg-convert").empty())
    GTEST_SKIP() << "no rsvg-convert on PATH; to run it, install librsvg2-bin (apt-get install "
                    "librsvg2-bin)";
  const auto p = testing::scenarioFromText(kScenario);
  RenderDef def;
  def.width = 320;
  def.height = 200;
  def.fps = 1;
  def.frames = false;
  def.figures = true;
  def.outDir = scratch("lockstep-render-svg");
  def.figureFormat = FigureFormat::Svg;
  const RenderReport svg = renderRun(p, run(p), def);
  ASSERT_TRUE(svg.ok) << svg.error;
  EXPECT_EQ(svg.figures, 5u);
  const auto figs = def.outDir / "figures";
  EXPECT_TRUE(std::filesystem::exists(figs / "contact-sheet.svg"));
  def.figureFormat = FigureFormat::Png;
  ASSERT_TRUE(renderRun(p, run(p), def).ok);
  const Scene scene(p, 320, 200);
  for (const char* step : {"step-000", "step-002", "step-004"}) {
    const auto svgFile = figs / (std::string(step) + ".svg");
    const auto fromSvg = figs / (std::string(step) + "-rsvg.png");
    // rsvg-convert parses the XML strictly: a malformed file fails here.
    ASSERT_EQ(
        std::system(
            ("rsvg-convert -o '" + fromSvg.string() + "' '" + svgFile.string() + "'").c_str()),
        0)
        << step;
    const Image a = loadPng(fromSvg), b = loadPng(figs / (std::string(step) + ".png"));
    ASSERT_EQ(a.width, b.width);
    ASSERT_EQ(a.height, b.height);
    // Probes: centres of every cell (robots, objects, floor, the wall), within a small
    // tolerance (two rasterizers).
    for (std::size_t i = 0; i < p.workspace.regionCount(); ++i) {
      const Eigen::Vector2d c = p.workspace.centre(core::RegionId::fromIndex(i));
      const Rgb x = pixel(a, scene.pixelOf(c.x(), c.y())),
                y = pixel(b, scene.pixelOf(c.x(), c.y()));
      EXPECT_NEAR(x.r, y.r, 12) << step << " region " << i;
      EXPECT_NEAR(x.g, y.g, 12) << step << " region " << i;
      EXPECT_NEAR(x.b, y.b, 12) << step << " region " << i;
    }
    const Rgb wallA = pixel(a, scene.pixelOf(3.5, 1.5)), wallB = pixel(b, scene.pixelOf(3.5, 1.5));
    EXPECT_NEAR(wallA.r, wallB.r, 12);
  }
  std::ifstream in(figs / "step-001.svg");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("<text"), std::string::npos) << "text stays text";
  EXPECT_NE(text.find(">r1</text>"), std::string::npos);
}

TEST(ContactSheet, AreaFilterKeepsThinLines) {
  Image src;
  src.width = 40;
  src.height = 8;
  src.rgb.assign(40 * 8 * 3, 255);
  for (int y = 0; y < 8; ++y)
    for (int c = 0; c < 3; ++c) src.rgb[(static_cast<std::size_t>(y) * 40 + 13) * 3 + c] = 0;
  const Image small = downscaleArea(src, 10, 2);
  ASSERT_EQ(small.width, 10);
  EXPECT_NEAR(pixel(small, 3, 0).r, 191, 1) << "a 1-pixel line becomes a quarter-dark pixel";
  EXPECT_EQ(pixel(small, 5, 1).r, 255);
}

}  // namespace
}  // namespace lockstep::render
