// The run picture: both files are written, the SVG is an SVG document, the PNG is 1200 px wide,
// keeps the world's aspect ratio, and shows the robot in red, the humans in blue and the
// obstacles in grey.
#include "tools/report/render.h"

#include <cairo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tools/report/run_builder.h"

namespace coopnav::report {
namespace {

using testing::AddHuman;
using testing::RobotCommand;
using testing::RobotRun;

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("coopnav_render_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

// A 10 m x `height_m` corridor: a wall block at the top, the robot driving along y = 1 towards
// +x, a human coming the other way at y = 2.5, and one proposal for the human.
RunLog CorridorRun(double height_m) {
  RunLog log = RobotRun(121, 0.05, {1.0, 1.0, 0.0}, [](double t) {
    return RobotCommand{t < 4.0 ? 1.0 : 0.8, 0.0};
  });
  log.scenario = "corridor";
  log.world.min_corner_in_map = {0.0, 0.0};
  log.world.max_corner_in_map = {10.0, height_m};
  log.world.obstacles.push_back(
      {{{0.0, height_m - 1.0}, {10.0, height_m - 1.0}, {10.0, height_m}, {0.0, height_m}}});
  HumanInfo h;
  h.track_id = 4;
  AddHuman(&log, h, [](double t) { return Vec2{9.0 - 0.8 * t, 2.5}; });
  Proposal p;
  p.time_s = 1.0;
  p.track_id = 4;
  for (int i = 0; i <= 10; ++i) {
    p.times_s.push_back(1.0 + 0.5 * i);
    p.positions_in_map.push_back({8.2 - 0.4 * i, 2.5 + 0.03 * i});
  }
  log.proposals.push_back(p);
  log.timing.plan_ms = {2.0, 3.0};
  return log;
}

struct PixelCounts {
  int width = 0;
  int height = 0;
  int red = 0;
  int blue = 0;
  int grey = 0;
};

PixelCounts ReadPng(const std::string& path) {
  PixelCounts c;
  cairo_surface_t* image = cairo_image_surface_create_from_png(path.c_str());
  if (cairo_surface_status(image) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(image);
    return c;
  }
  cairo_surface_flush(image);
  c.width = cairo_image_surface_get_width(image);
  c.height = cairo_image_surface_get_height(image);
  const int stride = cairo_image_surface_get_stride(image);
  const unsigned char* data = cairo_image_surface_get_data(image);
  for (int y = 0; y < c.height; ++y) {
    const auto* row = reinterpret_cast<const uint32_t*>(data + static_cast<ptrdiff_t>(y) * stride);
    for (int x = 0; x < c.width; ++x) {
      const int r = (row[x] >> 16) & 0xff;
      const int g = (row[x] >> 8) & 0xff;
      const int b = row[x] & 0xff;
      if (r > 190 && g < 70 && b < 70) ++c.red;
      if (b > 190 && r < 70 && g < 120) ++c.blue;
      if (r > 145 && r < 170 && std::abs(r - g) < 4 && std::abs(r - b) < 4) ++c.grey;
    }
  }
  cairo_surface_destroy(image);
  return c;
}

TEST(RenderTest, WritesAnSvgAndAPngWithTheRobotRedAndTheHumansBlue) {
  const std::string svg = TempPath("run.svg");
  const std::string png = TempPath("run.png");
  std::string error;
  ASSERT_TRUE(RenderRun(CorridorRun(5.0), svg, png, &error)) << error;

  std::ifstream svg_file(svg);
  std::stringstream svg_text;
  svg_text << svg_file.rdbuf();
  const std::string text = svg_text.str();
  EXPECT_EQ(text.rfind("<?xml", 0), 0u);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  EXPECT_NE(text.find("width=\"1200px\""), std::string::npos);
  EXPECT_GT(text.size(), 10000u);

  const PixelCounts c = ReadPng(png);
  EXPECT_EQ(c.width, 1200);
  EXPECT_GT(c.height, 800);
  EXPECT_GT(c.red, 500);    // robot path, markers' outlines, speed curve
  EXPECT_GT(c.blue, 500);   // human path, markers' outlines, distance curve
  EXPECT_GT(c.grey, 5000);  // the 10 m x 1 m wall at ~112 px/m
  std::filesystem::remove(svg);
  std::filesystem::remove(png);
}

TEST(RenderTest, MapKeepsTheWorldsAspectRatio) {
  // Same width (10 m -> 112 px/m), 2 m more height: the picture is 224 px taller.
  const std::string svg = TempPath("a.svg");
  const std::string png5 = TempPath("h5.png");
  const std::string png7 = TempPath("h7.png");
  std::string error;
  ASSERT_TRUE(RenderRun(CorridorRun(5.0), svg, png5, &error)) << error;
  ASSERT_TRUE(RenderRun(CorridorRun(7.0), svg, png7, &error)) << error;
  const PixelCounts c5 = ReadPng(png5);
  const PixelCounts c7 = ReadPng(png7);
  EXPECT_EQ(c7.width, 1200);
  EXPECT_EQ(c7.height - c5.height, 224);
  // The wall (1 m high, 10 m wide) has the same area in pixels in both.
  EXPECT_NEAR(c7.grey, c5.grey, 0.05 * c5.grey);
  std::filesystem::remove(svg);
  std::filesystem::remove(png5);
  std::filesystem::remove(png7);
}

TEST(RenderTest, WithoutWorldBoundsTheSceneIsFramedAroundWhatMoved) {
  RunLog log = CorridorRun(5.0);
  log.world = {};
  const std::string svg = TempPath("b.svg");
  const std::string png = TempPath("b.png");
  std::string error;
  ASSERT_TRUE(RenderRun(log, svg, png, &error)) << error;
  const PixelCounts c = ReadPng(png);
  EXPECT_EQ(c.width, 1200);
  EXPECT_GT(c.red, 500);
  EXPECT_GT(c.blue, 500);
  std::filesystem::remove(svg);
  std::filesystem::remove(png);
}

struct Rgb8 {
  int r = -1, g = -1, b = -1;
};

Rgb8 PixelAt(const std::string& png, Vec2 pixel) {
  Rgb8 c;
  cairo_surface_t* image = cairo_image_surface_create_from_png(png.c_str());
  if (cairo_surface_status(image) == CAIRO_STATUS_SUCCESS) {
    cairo_surface_flush(image);
    const int x = static_cast<int>(std::lround(pixel.x));
    const int y = static_cast<int>(std::lround(pixel.y));
    const ptrdiff_t offset = static_cast<ptrdiff_t>(y) * cairo_image_surface_get_stride(image);
    const auto* row =
        reinterpret_cast<const uint32_t*>(cairo_image_surface_get_data(image) + offset);
    c = {static_cast<int>((row[x] >> 16) & 0xff), static_cast<int>((row[x] >> 8) & 0xff),
         static_cast<int>(row[x] & 0xff)};
  }
  cairo_surface_destroy(image);
  return c;
}

int ColourDistance(Rgb8 a, Rgb8 b) {
  return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
}

TEST(RenderTest, MarkersOfTheSameSecondHaveTheSameColourOnRobotAndHuman) {
  const RunLog log = CorridorRun(5.0);
  const std::string svg = TempPath("e.svg");
  const std::string png = TempPath("e.png");
  std::string error;
  ASSERT_TRUE(RenderRun(log, svg, png, &error)) << error;
  // Inside each disc, 10 px below its centre (off the path line and the proposal above it).
  auto marker = [&](Vec2 centre_in_map) {
    return PixelAt(png, MapPointToPixel(log, centre_in_map) + Vec2{0.0, 10.0});
  };
  const Rgb8 robot_2s = marker({3.0, 1.0});  // robot at t = 2 s
  const Rgb8 human_2s = marker({7.4, 2.5});  // human at t = 2 s
  const Rgb8 robot_4s = marker({5.0, 1.0});
  const Rgb8 human_4s = marker({5.8, 2.5});
  ASSERT_GE(robot_2s.r, 0);
  EXPECT_LE(ColourDistance(robot_2s, human_2s), 6)
      << robot_2s.r << "," << robot_2s.g << "," << robot_2s.b << " vs " << human_2s.r << ","
      << human_2s.g << "," << human_2s.b;
  EXPECT_LE(ColourDistance(robot_4s, human_4s), 6);
  EXPECT_GE(ColourDistance(robot_2s, robot_4s), 40);  // another second, another colour
  // Off the markers the floor is near white.
  const Rgb8 floor = marker({3.5, 1.0});
  EXPECT_GE(floor.r + floor.g + floor.b, 3 * 240);
  std::filesystem::remove(svg);
  std::filesystem::remove(png);
}

TEST(RenderTest, EmptyLogStillGivesAPicture) {
  RunLog log;
  log.robot_goal_in_map = {3.0, 0.0, 0.0};
  const std::string svg = TempPath("f.svg");
  const std::string png = TempPath("f.png");
  std::string error;
  ASSERT_TRUE(RenderRun(log, svg, png, &error)) << error;
  EXPECT_EQ(ReadPng(png).width, 1200);
  std::filesystem::remove(svg);
  std::filesystem::remove(png);
}

TEST(RenderTest, UnwritablePathIsAnError) {
  std::string error;
  EXPECT_FALSE(RenderRun(CorridorRun(5.0), "/nonexistent-dir/run.svg", TempPath("c.png"), &error));
  EXPECT_NE(error.find("/nonexistent-dir/run.svg"), std::string::npos) << error;
  const std::string svg = TempPath("d.svg");
  error.clear();
  EXPECT_FALSE(RenderRun(CorridorRun(5.0), svg, "/nonexistent-dir/run.png", &error));
  EXPECT_NE(error.find("/nonexistent-dir/run.png"), std::string::npos) << error;
  std::filesystem::remove(svg);
}

}  // namespace
}  // namespace coopnav::report
