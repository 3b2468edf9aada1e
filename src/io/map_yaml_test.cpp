#include "io/map_yaml.h"

#include <gtest/gtest.h>
#include <stb_image_write.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace scout::io {
namespace {

namespace fs = std::filesystem;

constexpr const char* kYaml =
    "image: map.pgm\nresolution: 0.5\norigin: [-10.0, -10.0, 0.0]\nnegate: 0\n"
    "occupied_thresh: 0.65\nfree_thresh: 0.196\n";

TEST(ClassifyPixel, HandComputedCases) {
  // p = (255 − v)/255 against 0.65 and 0.196.
  EXPECT_EQ(classify_pixel(0, false, 0.65, 0.196), PixelClass::occupied);   // p = 1
  EXPECT_EQ(classify_pixel(254, false, 0.65, 0.196), PixelClass::free);     // p = 0.0039
  EXPECT_EQ(classify_pixel(205, false, 0.65, 0.196), PixelClass::unknown);  // p = 0.19608
  EXPECT_EQ(classify_pixel(89, false, 0.65, 0.196), PixelClass::occupied);  // p = 0.65098
  EXPECT_EQ(classify_pixel(90, false, 0.65, 0.196), PixelClass::unknown);   // p = 0.64706
  EXPECT_EQ(classify_pixel(206, false, 0.65, 0.196), PixelClass::free);     // p = 0.19216
  // With negate, p = v/255.
  EXPECT_EQ(classify_pixel(0, true, 0.65, 0.196), PixelClass::free);        // p = 0
  EXPECT_EQ(classify_pixel(254, true, 0.65, 0.196), PixelClass::occupied);  // p = 0.996
  EXPECT_EQ(classify_pixel(205, true, 0.65, 0.196), PixelClass::occupied);  // p = 0.804
  EXPECT_EQ(classify_pixel(100, true, 0.65, 0.196), PixelClass::unknown);   // p = 0.392
  // Exactly at a threshold is neither above occupied nor below free: p = 51/255 = 0.2.
  EXPECT_EQ(classify_pixel(204, false, 0.5, 0.2), PixelClass::unknown);
}

class MapYamlTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("scout-map-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& bytes) const {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path.string();
  }
  /// A binary PGM written by hand: header, then the bytes top row first.
  std::string pgm(const std::string& name, int w, int h, const std::vector<unsigned char>& px,
                  int maxval = 255) const {
    std::string s = "P5\n# by hand\n" + std::to_string(w) + " " + std::to_string(h) + "\n" +
                    std::to_string(maxval) + "\n";
    s.append(px.begin(), px.end());
    return write(name, s);
  }
  std::string png(const std::string& name, int w, int h, int channels,
                  const std::vector<unsigned char>& px) const {
    const std::string path = (dir_ / name).string();
    EXPECT_NE(stbi_write_png(path.c_str(), w, h, channels, px.data(), w * channels), 0);
    return path;
  }
  std::string yaml(const std::string& image, const std::string& extra = "negate: 0\n") const {
    return write("map.yaml", "image: " + image +
                                 "\nresolution: 0.5\norigin: [-10.0, -10.0, 0.0]\n" + extra +
                                 "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  }
  /// The bitmap's pixels top row first, as '#' and '.'.
  static std::string rows_of(const ObstacleBitmap& m) {
    std::string s;
    for (int b = m.rows - 1; b >= 0; --b) {
      for (int i = 0; i < m.columns; ++i) s += m.at(i, b) ? '#' : '.';
      if (b > 0) s += '/';
    }
    return s;
  }

  fs::path dir_;
};

TEST_F(MapYamlTest, PgmPixelsInTheMapFrame) {
  // Top row: occupied, free, unknown; bottom row: free, free, occupied.
  pgm("map.pgm", 3, 2, {0, 254, 205, 254, 254, 0});
  const std::string y = yaml("map.pgm");
  const ObstacleBitmap m = load_map(y, UnknownPixels::obstacle);
  EXPECT_EQ(m.columns, 3);
  EXPECT_EQ(m.rows, 2);
  EXPECT_EQ(m.resolution, 0.5);
  EXPECT_EQ(m.origin, (Vec2{-10, -10}));
  EXPECT_EQ(rows_of(m), "#.#/..#");
  // The top-left pixel (0, 0) of the image covers [−10, −9.5] × [−9.5, −9]: bitmap row 1.
  EXPECT_TRUE(m.at(0, 1));
  EXPECT_EQ(m.y_edge(1), -9.5);
  EXPECT_EQ(rows_of(load_map(y, UnknownPixels::free)), "#../..#");
  // negate: p = v/255, so 0 is free and 254 and 205 are occupied.
  EXPECT_EQ(rows_of(load_map(yaml("map.pgm", "negate: 1\n"), UnknownPixels::free)), ".##/##.");
}

TEST_F(MapYamlTest, PgmWithSmallerMaximumIsScaled) {
  // maxval 15: 15 → 255 (free), 0 → occupied, 12 → 204 (p = 0.2, unknown).
  pgm("map.pgm", 3, 1, {15, 0, 12}, 15);
  EXPECT_EQ(rows_of(load_map(yaml("map.pgm"), UnknownPixels::obstacle)), ".##");
  EXPECT_EQ(rows_of(load_map(yaml("map.pgm"), UnknownPixels::free)), ".#.");
}

TEST_F(MapYamlTest, EachPngType) {
  // Grey: occupied, free, unknown.
  png("g.png", 3, 1, 1, {0, 254, 205});
  EXPECT_EQ(rows_of(load_map(yaml("g.png"), UnknownPixels::free)), "#..");
  EXPECT_EQ(rows_of(load_map(yaml("g.png"), UnknownPixels::obstacle)), "#.#");
  // Grey + alpha: alpha ignored (a transparent black pixel is occupied, an opaque white free).
  png("ga.png", 3, 1, 2, {0, 0, 255, 255, 205, 128});
  EXPECT_EQ(rows_of(load_map(yaml("ga.png"), UnknownPixels::obstacle)), "#.#");
  // RGB: means 20 (occupied), 246.67 (free), 170 (p = 1/3, unknown).
  png("rgb.png", 3, 1, 3, {10, 20, 30, 250, 250, 240, 0, 255, 255});
  EXPECT_EQ(rows_of(load_map(yaml("rgb.png"), UnknownPixels::free)), "#..");
  EXPECT_EQ(rows_of(load_map(yaml("rgb.png"), UnknownPixels::obstacle)), "#.#");
  // RGBA: alpha ignored; with negate, mean 20 is free and 246.67 and 170 occupied
  png("rgba.png", 3, 1, 4, {10, 20, 30, 0, 250, 250, 240, 0, 0, 255, 255, 255});
  EXPECT_EQ(rows_of(load_map(yaml("rgba.png"), UnknownPixels::free)), "#..");
  // (p = 20/255, 246.67/255, 170/255 = 0.667 > 0.65).
  EXPECT_EQ(rows_of(load_map(yaml("rgba.png", "negate: 1\n"), UnknownPixels::free)), ".##");
  // Two rows: the image's top row is the bitmap's top row.
  png("tall.png", 1, 2, 1, {0, 255});
  EXPECT_EQ(rows_of(load_map(yaml("tall.png"), UnknownPixels::free)), "#/.");
}

/// The message of the InputError loading `yaml_path` throws, checking it names `file`.
std::string refusal(const std::string& yaml_path) {
  try {
    load_map(yaml_path, UnknownPixels::obstacle);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), yaml_path);
    return e.located();
  }
  ADD_FAILURE() << "loaded " << yaml_path;
  return {};
}

TEST_F(MapYamlTest, BadImagesAreRefusedNamingTheYamlAndKey) {
  const std::string y = yaml("map.pgm");
  EXPECT_NE(refusal(y).find("map.yaml:1: image " + (dir_ / "map.pgm").string() + ": cannot open"),
            std::string::npos)
      << refusal(y);
  write("map.pgm", "P5\n3 2\n255\n\x01\x02");
  EXPECT_NE(refusal(y).find(":1: image: truncated PGM: 2 of 6 pixel bytes"), std::string::npos);
  write("map.pgm", "P5\n3 2\n");
  EXPECT_NE(refusal(y).find(":1: image: truncated or malformed PGM header"), std::string::npos);
  pgm("map.pgm", 1, 1, {0, 0}, 65535);
  EXPECT_NE(refusal(y).find(":1: image: a 16-bit PGM is not supported"), std::string::npos);
  write("map.pgm", "this is not an image\n");
  EXPECT_NE(refusal(y).find(":1: image: not a PGM (P5) or PNG image"), std::string::npos);
  write("map.pgm", "P2\n1 1\n255\n0\n");
  EXPECT_NE(refusal(y).find("ASCII PGM (P2) is not supported"), std::string::npos);
  write("map.pgm", "\x89PNG\r\n\x1a\nnot really");
  EXPECT_NE(refusal(y).find(":1: image: cannot read the PNG"), std::string::npos);
  // 4097 × 4097 > 2^24: refused from the header, before any pixel is read.
  write("map.pgm", "P5\n4097 4097\n255\n");
  EXPECT_NE(refusal(y).find("4097 × 4097 pixels; at most 2^24"), std::string::npos);
  // Sides whose product overflows 64 bits (found by fuzzing): refused, not multiplied.
  write("map.pgm", "P5\n9999999999 9999999999\n255\n");
  EXPECT_NE(refusal(y).find("9999999999 × 9999999999 pixels; at most 2^24"), std::string::npos);
  write("map.pgm", "P5\n1 9999999999\n255\n");
  EXPECT_NE(refusal(y).find("1 × 9999999999 pixels; at most 2^24"), std::string::npos);
  png("big.png", 4097 * 4097 / 4096 + 1, 4096, 1, std::vector<unsigned char>(4097 * 4097 + 4096));
  EXPECT_NE(refusal(yaml("big.png")).find("pixels; at most 2^24"), std::string::npos);
  yaml("map.pgm");
  // Not a regular file: a directory, a symlink to a device, a FIFO (which must not block).
  fs::remove(dir_ / "map.pgm");
  fs::create_directory(dir_ / "map.pgm");
  EXPECT_NE(refusal(y).find(": is not a regular file"), std::string::npos) << refusal(y);
  fs::remove(dir_ / "map.pgm");
  fs::create_symlink("/dev/zero", dir_ / "map.pgm");
  EXPECT_NE(refusal(y).find(": is not a regular file"), std::string::npos);
  fs::remove(dir_ / "map.pgm");
  ASSERT_EQ(::mkfifo((dir_ / "map.pgm").c_str(), 0600), 0);
  EXPECT_NE(refusal(y).find(": is not a regular file"), std::string::npos);
}

TEST_F(MapYamlTest, BadYamlIsRefusedNamingTheKey) {
  pgm("map.pgm", 1, 1, {254});
  const auto with = [&](const std::string& text) { return refusal(write("map.yaml", text)); };
  const auto contains = [](const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
  };
  const std::string base = kYaml;
  const auto without = [&](const std::string& key) {
    std::string out;
    std::size_t at = 0;
    while (at < base.size()) {
      const std::size_t end = base.find('\n', at);
      const std::string line = base.substr(at, end - at + 1);
      if (line.rfind(key + ":", 0) != 0) out += line;
      at = end + 1;
    }
    return out;
  };
  for (const char* key : {"image", "resolution", "origin", "occupied_thresh", "free_thresh"}) {
    const std::string message = with(without(key));
    EXPECT_TRUE(contains(message, "map.yaml: missing key " + std::string(key))) << message;
  }
  const auto replaced = [&](const std::string& key, const std::string& value) {
    return with(without(key) + key + ": " + value + "\n");
  };
  EXPECT_TRUE(contains(replaced("resolution", "0"), ":6: resolution: must be"));
  EXPECT_TRUE(contains(replaced("resolution", "-0.05"), ":6: resolution: must be"));
  EXPECT_TRUE(contains(replaced("resolution", ".nan"), ":6: resolution: must be"));
  EXPECT_TRUE(contains(replaced("resolution", "nan"), ":6: resolution: must be"));
  EXPECT_TRUE(contains(replaced("resolution", "[1, 2]"), ":6: resolution: must be"));
  EXPECT_TRUE(contains(replaced("free_thresh", "0.65"), "free_thresh: must be less than"));
  EXPECT_TRUE(contains(replaced("free_thresh", "0.9"), "free_thresh: must be less than"));
  EXPECT_TRUE(contains(replaced("free_thresh", "-0.1"), "free_thresh: must be a number in [0, 1]"));
  EXPECT_TRUE(
      contains(replaced("occupied_thresh", "1.5"), "occupied_thresh: must be a number in [0, 1]"));
  EXPECT_TRUE(contains(replaced("origin", "[1, 2, 0.5]"), ":6: origin: a yaw other than 0"));
  EXPECT_TRUE(contains(replaced("origin", "[1, 2]"), "origin: must be a list of three"));
  EXPECT_TRUE(contains(replaced("origin", "[1, .inf, 0]"), "origin: must be three finite"));
  EXPECT_TRUE(contains(replaced("negate", "2"), "negate: must be 0 or 1"));
  EXPECT_TRUE(contains(replaced("mode", "raw"), "mode: must be trinary or scale"));
  EXPECT_TRUE(contains(replaced("origin", "{x: 1}"), "nothing nested deeper"));
  EXPECT_TRUE(contains(with(base + "resolution: 1\n"), ":7: key resolution is given twice"));
  EXPECT_TRUE(contains(with("- a\n- b\n"), "must be a mapping"));
  EXPECT_TRUE(contains(with(""), "the YAML is empty"));
  EXPECT_TRUE(contains(with("image: a: b\n"), "not valid YAML")) << with("image: a: b\n");
  // A YAML bomb: every level doubles the one before through aliases.
  std::string bomb = "a: &a [x, x, x, x, x, x, x, x, x]\n";
  for (char c = 'b'; c <= 'k'; ++c) {
    const char prev = static_cast<char>(c - 1);
    bomb += std::string(1, c) + ": &" + c + " [*" + prev + ", *" + prev + ", *" + prev + "]\n";
  }
  EXPECT_TRUE(contains(with(bomb + base), "anchors and aliases are not allowed")) << with(bomb);
  // Deep nesting is refused at the first level too deep, never recursed into.
  EXPECT_TRUE(contains(with("origin: " + std::string(60000, '[') + "\n"), "nested deeper"));
  EXPECT_TRUE(contains(with(std::string(70000, '#')), "is larger than"));
}

}  // namespace
}  // namespace scout::io

namespace scout::io {
namespace {

// Found by the map_image fuzz target: 83 bytes whose IDAT chunk claims 1.3 GB made stb_image
// allocate that much before failing. A chunk must fit in the file.
TEST(MapImageFuzzRegression, APngChunkLongerThanTheFileIsRefusedBeforeDecoding) {
  std::ifstream in(
      std::string(SCOUT_SOURCE_DIR) + "/fuzz/regressions/map_image/png-chunk-claims-1.3-gb",
      std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(bytes.size(), 83u);
  try {
    decode_map_image(bytes, "map.yaml", 3);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.located(),
              "map.yaml:3: image: cannot read the PNG: its IDAT chunk claims 1392508954 bytes, "
              "more than the file holds");
  }
}

}  // namespace
}  // namespace scout::io
