#include "global/map_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace coopnav::global {
namespace {

class MapIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("coopnav_map_io_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& content) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << content;
    return path;
  }
  std::string Yaml(const std::string& image, const std::string& extra = "negate: 0\n") {
    return Write("map.yaml", "image: " + image +
                                 "\nresolution: 0.1\norigin: [-1.0, 2.0, 0.0]\n"
                                 "occupied_thresh: 0.65\nfree_thresh: 0.196\n" +
                                 extra);
  }
  std::filesystem::path dir_;
};

// A 3 x 2 image: top row black (occupied), white (free), mid grey (unknown);
// bottom row white, black, white.
const std::string kP2 = "P2\n# a comment\n3 2\n255\n0 255 128\n255 0 255\n";

TEST_F(MapIoTest, AsciiPgmTrinaryFlipsRowsAndAppliesThresholds) {
  Write("map.pgm", kP2);
  const auto map = LoadMap(Yaml("map.pgm"));
  ASSERT_TRUE(map.ok()) << map.error;
  const OccupancyGridMsg& g = map.value;
  EXPECT_EQ(g.width, 3u);
  EXPECT_EQ(g.height, 2u);
  EXPECT_FLOAT_EQ(g.resolution_m, 0.1f);
  EXPECT_DOUBLE_EQ(g.origin.x, -1.0);
  EXPECT_DOUBLE_EQ(g.origin.y, 2.0);
  // Grid row 0 = image bottom row.
  EXPECT_EQ(g.data[0], 0);
  EXPECT_EQ(g.data[1], 100);
  EXPECT_EQ(g.data[2], 0);
  // Grid row 1 = image top row: black occupied, white free, grey (p = 0.498) unknown.
  EXPECT_EQ(g.data[3], 100);
  EXPECT_EQ(g.data[4], 0);
  EXPECT_EQ(g.data[5], -1);
}

TEST_F(MapIoTest, BinaryPgmMatchesAscii) {
  std::string p5 = "P5\n3 2\n255\n";
  for (int v : {0, 255, 128, 255, 0, 255}) p5.push_back(static_cast<char>(v));
  Write("a.pgm", kP2);
  Write("b.pgm", p5);
  const auto a = LoadMap(Yaml("a.pgm"));
  const auto b = LoadMap(Yaml("b.pgm"));
  ASSERT_TRUE(a.ok()) << a.error;
  ASSERT_TRUE(b.ok()) << b.error;
  EXPECT_EQ(a.value.data, b.value.data);
}

TEST_F(MapIoTest, SixteenBitBinaryPgm) {
  std::string p5 = "P5 2 1 65535\n";
  for (int v : {0, 65535}) {
    p5.push_back(static_cast<char>(v >> 8));
    p5.push_back(static_cast<char>(v & 0xff));
  }
  Write("m.pgm", p5);
  const auto map = LoadMap(Yaml("m.pgm"));
  ASSERT_TRUE(map.ok()) << map.error;
  EXPECT_EQ(map.value.data, (std::vector<int8_t>{100, 0}));
}

TEST_F(MapIoTest, NegateSwapsFreeAndOccupied) {
  Write("map.pgm", kP2);
  const auto map = LoadMap(Yaml("map.pgm", "negate: 1\n"));
  ASSERT_TRUE(map.ok()) << map.error;
  EXPECT_EQ(map.value.data[3], 0);    // black is free when negated
  EXPECT_EQ(map.value.data[4], 100);  // white is occupied
  EXPECT_EQ(map.value.data[5], -1);   // grey stays unknown
}

TEST_F(MapIoTest, ScaleModeGivesIntermediateValues) {
  Write("map.pgm", "P2 1 1 255 128\n");
  const auto map = LoadMap(Yaml("map.pgm", "negate: 0\nmode: scale\n"));
  ASSERT_TRUE(map.ok()) << map.error;
  // p = 127/255 = 0.498; ratio = (0.498 - 0.196) / (0.65 - 0.196) = 0.665 -> 1 + 98 * 0.665 = 66.
  EXPECT_EQ(map.value.data[0], 66);
}

TEST_F(MapIoTest, RawModeKeepsPixelValues) {
  Write("map.pgm", "P2 3 1 255 0 42 200\n");
  const auto map = LoadMap(Yaml("map.pgm", "negate: 0\nmode: raw\n"));
  ASSERT_TRUE(map.ok()) << map.error;
  EXPECT_EQ(map.value.data, (std::vector<int8_t>{0, 42, -1}));
}

TEST_F(MapIoTest, AbsoluteImagePathIsUsedAsIs) {
  const std::string image = Write("abs.pgm", kP2);
  const auto map = LoadMap(Yaml(image));
  ASSERT_TRUE(map.ok()) << map.error;
  EXPECT_EQ(map.value.width, 3u);
}

TEST_F(MapIoTest, ErrorsNameTheFileAndTheProblem) {
  {
    const auto r = LoadMap((dir_ / "missing.yaml").string());
    EXPECT_NE(r.error.find("missing.yaml: cannot open"), std::string::npos) << r.error;
  }
  {
    const auto r = LoadMap(Yaml("nothere.pgm"));
    EXPECT_NE(r.error.find("nothere.pgm: cannot open image"), std::string::npos) << r.error;
  }
  {
    Write("bad.pgm", "P6\n1 1\n255\nabc");
    const auto r = LoadMap(Yaml("bad.pgm"));
    EXPECT_NE(r.error.find("not a PGM"), std::string::npos) << r.error;
  }
  {
    Write("short.pgm", "P5\n4 4\n255\nab");
    const auto r = LoadMap(Yaml("short.pgm"));
    EXPECT_NE(r.error.find("truncated P5 raster"), std::string::npos) << r.error;
  }
  {
    Write("big.pgm", "P2 2 1 255 0 300\n");
    const auto r = LoadMap(Yaml("big.pgm"));
    EXPECT_NE(r.error.find("exceeds maxval"), std::string::npos) << r.error;
  }
  {
    Write("map.pgm", kP2);
    const std::string path =
        Write("nores.yaml", "image: map.pgm\norigin: [0, 0, 0]\nnegate: 0\n"
                            "occupied_thresh: 0.65\nfree_thresh: 0.2\n");
    const auto r = LoadMap(path);
    EXPECT_NE(r.error.find("resolution: missing"), std::string::npos) << r.error;
  }
  {
    const std::string path =
        Write("thr.yaml", "image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                          "occupied_thresh: 0.2\nfree_thresh: 0.6\n");
    const auto r = LoadMap(path);
    EXPECT_NE(r.error.find("free_thresh: must be below occupied_thresh"), std::string::npos)
        << r.error;
  }
  {
    const std::string path =
        Write("org.yaml", "image: map.pgm\nresolution: 0.05\norigin: [0, 0]\nnegate: 0\n"
                          "occupied_thresh: 0.65\nfree_thresh: 0.2\n");
    const auto r = LoadMap(path);
    EXPECT_NE(r.error.find("origin: expected [x, y, yaw]"), std::string::npos) << r.error;
  }
  {
    const auto r = LoadMap(Yaml("map.pgm", "negate: 0\nmode: fancy\n"));
    EXPECT_NE(r.error.find("mode: 'fancy'"), std::string::npos) << r.error;
  }
  {
    const std::string path = Write("syntax.yaml", "image: [unclosed\n");
    const auto r = LoadMap(path);
    EXPECT_NE(r.error.find("YAML syntax error"), std::string::npos) << r.error;
  }
}

}  // namespace
}  // namespace coopnav::global
