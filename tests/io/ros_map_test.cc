// Tests for rhap::io ROS map_server maps: trinary/raw semantics, negate and thresholds, the
// pixel-centre geometry, P5/P2/16-bit PGM and PNG images, every error case, a write/read round
// trip and the real Oxford-IHM map from data/.
#include "rhap/io/ros_map.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <random>
#include <string>
#include <vector>

#include "rhap/core/error.h"
#include "rhap/grid/occupancy.h"
#include "support/temp_dir.h"

namespace rhap::io {
namespace {

namespace fs = std::filesystem;

class RosMapTest : public test::TempDirTest {
 protected:
  // Writes map.yaml with `image` and `extra` lines after the three required keys.
  std::string yaml(const std::string& image, const std::string& extra = "",
                   const std::string& origin = "[0.0, 0.0, 0.0]", const std::string& res = "0.1") {
    const std::string p = path("map.yaml");
    write_file(p,
               "image: " + image + "\nresolution: " + res + "\norigin: " + origin + "\n" + extra);
    return p;
  }
  static void write_file(const std::string& p, const std::string& bytes) {
    std::ofstream out(p, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
};

void expect_error(const std::function<void()>& fn, std::initializer_list<std::string> parts) {
  try {
    fn();
    ADD_FAILURE() << "no rhap::Error thrown; expected one mentioning '" << *parts.begin() << "'";
  } catch (const Error& e) {
    const std::string msg = e.what();
    for (const auto& p : parts) {
      EXPECT_NE(msg.find(p), std::string::npos) << "message lacks '" << p << "': " << msg;
    }
  }
}

// Binary 8-bit PGM of `rows` (top row first).
std::string pgm8(const std::vector<std::vector<int>>& rows, const std::string& comment = "") {
  std::string s = "P5\n" + comment + std::to_string(rows[0].size()) + " " +
                  std::to_string(rows.size()) + "\n255\n";
  for (const auto& r : rows) {
    for (int v : r) s += static_cast<char>(v);
  }
  return s;
}

// --- A minimal PNG encoder for the OpenCV path: stored (uncompressed) deflate blocks. ---
uint32_t crc32(const std::string& data) {
  uint32_t c = 0xffffffffu;
  for (unsigned char b : data) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}
std::string be32(uint32_t v) {
  std::string s(4, '\0');
  for (int i = 0; i < 4; ++i) s[i] = static_cast<char>((v >> (24 - 8 * i)) & 0xff);
  return s;
}
std::string png_chunk(const std::string& type, const std::string& data) {
  return be32(static_cast<uint32_t>(data.size())) + type + data + be32(crc32(type + data));
}
// `channels` 1 (grey) or 3 (RGB); 8-bit samples, rows top first, interleaved channels.
std::string png8(int width, int height, int channels, const std::vector<int>& samples) {
  std::string raw;
  for (int r = 0; r < height; ++r) {
    raw += '\0';  // filter type None
    for (int i = 0; i < width * channels; ++i) {
      raw += static_cast<char>(samples[static_cast<size_t>(r * width * channels + i)]);
    }
  }
  std::string z = "\x78\x01";
  for (size_t off = 0; off < raw.size() || off == 0; off += 65535) {
    const size_t n = std::min<size_t>(65535, raw.size() - off);
    const bool last = off + n >= raw.size();
    z += static_cast<char>(last ? 1 : 0);
    z += static_cast<char>(n & 0xff);
    z += static_cast<char>(n >> 8);
    z += static_cast<char>(~n & 0xff);
    z += static_cast<char>((~n >> 8) & 0xff);
    z += raw.substr(off, n);
    if (last) break;
  }
  uint32_t a = 1, b = 0;
  for (unsigned char ch : raw) {
    a = (a + ch) % 65521;
    b = (b + a) % 65521;
  }
  z += be32((b << 16) | a);
  std::string ihdr = be32(width) + be32(height);
  ihdr += static_cast<char>(8);
  ihdr += static_cast<char>(channels == 1 ? 0 : 2);
  ihdr += std::string(3, '\0');
  return std::string("\x89PNG\r\n\x1a\n", 8) + png_chunk("IHDR", ihdr) + png_chunk("IDAT", z) +
         png_chunk("IEND", "");
}

// Occupancy of image pixel (row r, column c) of an image `height` rows tall.
uint8_t occ_at(const RosMap& m, int r, int c) {
  const int64_t h = m.occupancy.size()[1];
  return m.occupancy.at(Vec2i(c, h - 1 - r));
}
uint8_t unk_at(const RosMap& m, int r, int c) {
  const int64_t h = m.unknown_mask.size()[1];
  return m.unknown_mask.at(Vec2i(c, h - 1 - r));
}

// Pixel values and their trinary class with the default thresholds (0.65 / 0.196), negate 0:
// p = (255 − v)/255.  0 → 1.0 occ; 50 → 0.80 occ; 100 → 0.61 unknown; 205 → 0.19608 unknown;
// 206 → 0.192 free; 254 → 0.004 free; 255 → 0 free.
const std::vector<std::vector<int>> kRows = {{0, 254, 205, 50}, {255, 100, 206, 0}};

TEST_F(RosMapTest, TrinaryDefaults) {
  write_file(path("m.pgm"), pgm8(kRows));
  const RosMap m = read_ros_map(yaml("m.pgm"));
  ASSERT_EQ(m.occupancy.size(), Vec2i(4, 2));
  const std::vector<std::vector<int>> occ = {{1, 0, 0, 1}, {0, 0, 0, 1}};
  const std::vector<std::vector<int>> unk = {{0, 0, 1, 0}, {0, 1, 0, 0}};
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 4; ++c) {
      EXPECT_EQ(occ_at(m, r, c), occ[r][c]) << r << "," << c;
      EXPECT_EQ(unk_at(m, r, c), unk[r][c]) << r << "," << c;
    }
  }
  EXPECT_EQ(m.image_path, path("m.pgm"));
  EXPECT_EQ(m.mode, "trinary");
  EXPECT_FALSE(m.negate);
  EXPECT_DOUBLE_EQ(m.occupied_thresh, 0.65);
  EXPECT_DOUBLE_EQ(m.free_thresh, 0.196);

  // Unknown cells enter the occupancy as occupied when asked.
  const RosMap mo = read_ros_map(yaml("m.pgm"), RosMapOptions{.unknown_is_occupied = true});
  EXPECT_EQ(occ_at(mo, 0, 2), 1);
  EXPECT_EQ(occ_at(mo, 1, 1), 1);
  EXPECT_EQ(occ_at(mo, 0, 1), 0);
  EXPECT_EQ(mo.unknown_mask.values(), m.unknown_mask.values());
}

TEST_F(RosMapTest, NegateAndThresholds) {
  write_file(path("m.pgm"), pgm8(kRows));
  // negate 1: p = v/255.  0 → 0 free; 254 → occ; 205 → 0.80 occ; 50 → 0.196 unknown;
  // 255 → occ; 100 → 0.39 unknown; 206 → occ.
  const RosMap n = read_ros_map(yaml("m.pgm", "negate: 1\n"));
  EXPECT_TRUE(n.negate);
  const std::vector<std::vector<int>> occ = {{0, 1, 1, 0}, {1, 0, 1, 0}};
  const std::vector<std::vector<int>> unk = {{0, 0, 0, 1}, {0, 1, 0, 0}};
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 4; ++c) {
      EXPECT_EQ(occ_at(n, r, c), occ[r][c]) << r << "," << c;
      EXPECT_EQ(unk_at(n, r, c), unk[r][c]) << r << "," << c;
    }
  }
  // Thresholds 0.5 / 0.3 (negate 0): 100 → 0.61 occupied; 205 → 0.196 free; 206 free.
  const RosMap t = read_ros_map(yaml("m.pgm", "occupied_thresh: 0.5\nfree_thresh: 0.3\n"));
  EXPECT_EQ(occ_at(t, 1, 1), 1);
  EXPECT_EQ(unk_at(t, 1, 1), 0);
  EXPECT_EQ(occ_at(t, 0, 2), 0);
  EXPECT_EQ(unk_at(t, 0, 2), 0);
  EXPECT_EQ(t.unknown_mask.values(), std::vector<uint8_t>(8, 0));
  // Explicit mode: trinary and boolean negate are accepted.
  EXPECT_NO_THROW(read_ros_map(yaml("m.pgm", "mode: trinary\nnegate: false\n")));
}

TEST_F(RosMapTest, GeometryUsesPixelCentres) {
  // 4 x 2 image, 0.1 m, lower-left corner of the lower-left pixel at (1.0, -2.0).
  std::vector<std::vector<int>> rows = {{0, 254, 254, 254}, {254, 254, 254, 254}};
  write_file(path("m.pgm"), pgm8(rows));
  const RosMap m = read_ros_map(yaml("m.pgm", "", "[1.0, -2.0, 0.0]", "0.1"));
  const auto& g = m.occupancy.geometry();
  EXPECT_EQ(g.size, Vec2i(4, 2));
  EXPECT_NEAR(g.origin_m[0], 1.05, 1e-12);
  EXPECT_NEAR(g.origin_m[1], -1.95, 1e-12);
  EXPECT_DOUBLE_EQ(g.voxel_size_m[0], 0.1);
  EXPECT_DOUBLE_EQ(g.voxel_size_m[1], 0.1);
  EXPECT_EQ(m.unknown_mask.geometry(), g);
  EXPECT_DOUBLE_EQ(m.resolution_m, 0.1);
  EXPECT_EQ(m.origin, Vec3(1.0, -2.0, 0.0));
  // The map covers exactly [1.0, 1.4] x [-2.0, -1.8].
  EXPECT_NEAR(g.min_corner_m()[0], 1.0, 1e-12);
  EXPECT_NEAR(g.min_corner_m()[1], -2.0, 1e-12);
  EXPECT_NEAR(g.max_corner_m()[0], 1.4, 1e-12);
  EXPECT_NEAR(g.max_corner_m()[1], -1.8, 1e-12);
  // The top-left pixel (the only occupied one) is the cell at x in [1.0, 1.1], y in [-1.9, -1.8].
  EXPECT_EQ(g.index_of(Vec2(1.05, -1.85)), Vec2i(0, 1));
  EXPECT_EQ(m.occupancy.at(Vec2i(0, 1)), 1);
  EXPECT_EQ(grid::count_occupied(m.occupancy), 1);
}

TEST_F(RosMapTest, AsciiPgmWithCommentsAndOtherMaxval) {
  // P2, maxval 15: p = (15 − v)/15. 0 → occ; 15 → free; 10 → 0.33 unknown; 3 → 0.8 occ.
  write_file(path("a.pgm"),
             "P2\n# a comment\n3 # width\n# another\n2\n15\n0 15 10\n# in the raster\n3\n 15 15\n");
  const RosMap m = read_ros_map(yaml("a.pgm"));
  ASSERT_EQ(m.occupancy.size(), Vec2i(3, 2));
  EXPECT_EQ(occ_at(m, 0, 0), 1);
  EXPECT_EQ(occ_at(m, 0, 1), 0);
  EXPECT_EQ(unk_at(m, 0, 2), 1);
  EXPECT_EQ(occ_at(m, 1, 0), 1);
  EXPECT_EQ(occ_at(m, 1, 2), 0);
  EXPECT_EQ(unk_at(m, 1, 2), 0);
  const GrayImage img = read_pgm(path("a.pgm"));
  EXPECT_EQ(img.maxval, 15);
  EXPECT_EQ(img.samples, (std::vector<uint16_t>{0, 15, 10, 3, 15, 15}));
}

TEST_F(RosMapTest, SixteenBitPgmIsBigEndian) {
  // maxval 65535. 0xFF00 = 65280 → p = 0.0039 free (byte-swapped it would read 255 → occupied);
  // 0x0001 → occupied; 0x8000 → 0.49999 unknown; 0xFFFF → free.
  std::string s = "P5 2 2 65535\n";
  for (int v : {0xFF00, 0x0001, 0x8000, 0xFFFF}) {
    s += static_cast<char>(v >> 8);
    s += static_cast<char>(v & 0xff);
  }
  write_file(path("w.pgm"), s);
  const RosMap m = read_ros_map(yaml("w.pgm"));
  EXPECT_EQ(occ_at(m, 0, 0), 0);
  EXPECT_EQ(unk_at(m, 0, 0), 0);
  EXPECT_EQ(occ_at(m, 0, 1), 1);
  EXPECT_EQ(unk_at(m, 1, 0), 1);
  EXPECT_EQ(occ_at(m, 1, 1), 0);
  EXPECT_EQ(unk_at(m, 1, 1), 0);
  EXPECT_EQ(read_pgm(path("w.pgm")).samples, (std::vector<uint16_t>{0xFF00, 1, 0x8000, 0xFFFF}));
}

TEST_F(RosMapTest, PngMaps) {
  // Grey PNG, same pixels as kRows.
  std::vector<int> grey;
  for (const auto& r : kRows) grey.insert(grey.end(), r.begin(), r.end());
  write_file(path("m.png"), png8(4, 2, 1, grey));
  write_file(path("m.pgm"), pgm8(kRows));
  const RosMap png = read_ros_map(yaml("m.png"));
  const RosMap pgm = read_ros_map(yaml("m.pgm"));
  EXPECT_EQ(png.occupancy.geometry(), pgm.occupancy.geometry());
  EXPECT_EQ(png.occupancy.values(), pgm.occupancy.values());
  EXPECT_EQ(png.unknown_mask.values(), pgm.unknown_mask.values());
  // Colour PNG: the channels are averaged. (0, 0, 30) → 10 occupied; (254, 254, 254) free;
  // (255, 255, 105) → 205 unknown.
  write_file(path("c.png"), png8(3, 1, 3, {0, 0, 30, 254, 254, 254, 255, 255, 105}));
  const RosMap c = read_ros_map(yaml("c.png"));
  EXPECT_EQ(occ_at(c, 0, 0), 1);
  EXPECT_EQ(occ_at(c, 0, 1), 0);
  EXPECT_EQ(unk_at(c, 0, 1), 0);
  EXPECT_EQ(unk_at(c, 0, 2), 1);
  // Not decodable.
  write_file(path("x.png"), "not a png");
  expect_error([&] { read_ros_map(yaml("x.png")); },
               {path("x.png"), "not a PNG file", "PGM (P5/P2) or PNG"});
}

TEST_F(RosMapTest, RawMode) {
  // raw: 0..100 is the occupancy percent, 255 unknown. 0 free, 100 occ, 50 unknown, 255 unknown.
  write_file(path("r.pgm"), pgm8({{0, 100, 50, 255}}));
  const RosMap m = read_ros_map(yaml("r.pgm", "mode: raw\n"));
  EXPECT_EQ(m.mode, "raw");
  EXPECT_EQ(occ_at(m, 0, 0), 0);
  EXPECT_EQ(unk_at(m, 0, 0), 0);
  EXPECT_EQ(occ_at(m, 0, 1), 1);
  EXPECT_EQ(unk_at(m, 0, 2), 1);
  EXPECT_EQ(unk_at(m, 0, 3), 1);
  write_file(path("bad.pgm"), pgm8({{0, 150}}));
  expect_error([&] { read_ros_map(yaml("bad.pgm", "mode: raw\n")); },
               {path("bad.pgm"), "raw value 150", "row 0, column 1", "0..100"});
}

TEST_F(RosMapTest, WriteReadRoundTrip) {
  const auto g = grid::GridGeometry2::make(Vec2i(37, 23), Vec2(-3.2, 1.7), 0.05);
  grid::OccupancyGrid2 occ(g);
  grid::Grid2<uint8_t> unknown(g);
  std::mt19937 rng(7);
  for (int64_t i = 0; i < occ.count(); ++i) {
    const int k = static_cast<int>(rng() % 3);
    occ[i] = k == 1 ? 1 : 0;
    unknown[i] = k == 2 ? 1 : 0;
  }
  const std::string p = path("out.yaml");
  write_ros_map(p, occ, &unknown);
  ASSERT_TRUE(fs::exists(path("out.pgm")));
  // The image: 0 occupied, 254 free, 205 unknown; the top row is the highest y.
  const GrayImage img = read_pgm(path("out.pgm"));
  EXPECT_EQ(img.width, 37);
  EXPECT_EQ(img.height, 23);
  EXPECT_EQ(img.samples[0], unknown.at(Vec2i(0, 22)) ? 205 : occ.at(Vec2i(0, 22)) != 0 ? 0 : 254);
  for (uint16_t v : img.samples) EXPECT_TRUE(v == 0 || v == 205 || v == 254) << v;

  const RosMap m = read_ros_map(p);
  EXPECT_EQ(m.occupancy.size(), g.size);
  EXPECT_NEAR((m.occupancy.geometry().origin_m - g.origin_m).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.resolution_m, 0.05);
  EXPECT_NEAR(m.origin[0], -3.225, 1e-12);
  EXPECT_NEAR(m.origin[1], 1.675, 1e-12);
  EXPECT_EQ(m.occupancy.values(), occ.values());
  EXPECT_EQ(m.unknown_mask.values(), unknown.values());

  // Without an unknown mask everything is occupied or free.
  write_ros_map(p, occ);
  const RosMap m2 = read_ros_map(p);
  EXPECT_EQ(m2.occupancy.values(), occ.values());
  EXPECT_EQ(grid::count_occupied(m2.unknown_mask), 0);
}

TEST_F(RosMapTest, WriteErrors) {
  const auto g = grid::GridGeometry2::make(Vec2i(3, 2), Vec2(0, 0), 0.1);
  grid::OccupancyGrid2 occ(g);
  const std::string p = path("missing_dir/map.yaml");
  expect_error([&] { write_ros_map(p, occ); }, {p, "does not exist"});
  const auto g_rect = grid::GridGeometry2::make(Vec2i(3, 2), Vec2(0, 0), Vec2(0.1, 0.2));
  expect_error([&] { write_ros_map(path("r.yaml"), grid::OccupancyGrid2(g_rect)); },
               {path("r.yaml"), "square"});
  grid::Grid2<uint8_t> other(grid::GridGeometry2::make(Vec2i(2, 2), Vec2(0, 0), 0.1));
  expect_error([&] { write_ros_map(path("u.yaml"), occ, &other); },
               {path("u.yaml"), "unknown mask"});
}

TEST_F(RosMapTest, YamlErrors) {
  write_file(path("m.pgm"), pgm8(kRows));
  expect_error([&] { read_ros_map(path("none.yaml")); }, {path("none.yaml"), "not found"});

  const std::string p = path("map.yaml");
  write_file(p, "image: [unclosed\nresolution: 0.1\n");
  expect_error([&] { read_ros_map(p); }, {p, "malformed YAML"});
  write_file(p, "- just\n- a list\n");
  expect_error([&] { read_ros_map(p); }, {p, "mapping"});
  write_file(p, "resolution: 0.1\norigin: [0, 0, 0]\n");
  expect_error([&] { read_ros_map(p); }, {p, "missing", "'image'"});
  write_file(p, "image: m.pgm\norigin: [0, 0, 0]\n");
  expect_error([&] { read_ros_map(p); }, {p, "missing", "'resolution'"});
  write_file(p, "image: m.pgm\nresolution: 0.1\n");
  expect_error([&] { read_ros_map(p); }, {p, "missing", "'origin'"});

  expect_error([&] { read_ros_map(yaml("gone.pgm")); }, {p, path("gone.pgm"), "not found"});
  expect_error([&] { read_ros_map(yaml("m.pgm", "colour: blue\n")); },
               {p, "unknown key 'colour'", "allowed keys"});
  expect_error([&] { read_ros_map(yaml("m.pgm", "", "[0.0, 0.0, 0.5]")); },
               {p, "yaw", "rotated maps are not supported"});
  expect_error([&] { read_ros_map(yaml("m.pgm", "", "[0.0, 0.0]")); }, {p, "'origin'", "3"});
  expect_error([&] { read_ros_map(yaml("m.pgm", "", "[0.0, abc, 0.0]")); },
               {p, "'origin'", "number", "abc"});
  expect_error([&] { read_ros_map(yaml("m.pgm", "mode: scale\n")); },
               {p, "'scale' is not supported", "trinary"});
  expect_error([&] { read_ros_map(yaml("m.pgm", "mode: fancy\n")); }, {p, "'mode'", "fancy"});
  expect_error([&] { read_ros_map(yaml("m.pgm", "negate: 2\n")); }, {p, "'negate'", "0 or 1"});
  // Outside 0.1 mm … 100 m per pixel distances underflow to 0 or overflow (1e-300, 1e308).
  for (const std::string res : {"0", "-0.05", "1e-300", "0.00009", "1e308", "101"}) {
    expect_error([&] { read_ros_map(yaml("m.pgm", "", "[0, 0, 0]", res)); },
                 {p, "'resolution'", "[0.0001, 100]"});
  }
  expect_error([&] { read_ros_map(yaml("m.pgm", "", "[0, 0, 0]", "fine")); },
               {p, "'resolution'", "number", "fine"});
  expect_error([&] { read_ros_map(yaml("m.pgm", "", "[0, 0, 0]", ".nan")); },
               {p, "'resolution'", "finite"});
  expect_error([&] { read_ros_map(yaml("m.pgm", "occupied_thresh: 0.1\nfree_thresh: 0.5\n")); },
               {p, "free_thresh", "occupied_thresh"});
  expect_error([&] { read_ros_map(yaml("m.pgm", "occupied_thresh: 1.5\n")); },
               {p, "occupied_thresh"});
}

TEST_F(RosMapTest, PgmErrors) {
  const std::string q = path("q.pgm");
  auto expect_pgm_error = [&](const std::string& bytes, std::initializer_list<std::string> parts) {
    write_file(q, bytes);
    expect_error([&] { read_ros_map(yaml("q.pgm")); }, parts);
  };
  expect_pgm_error("P6\n2 2\n255\n............", {q, "bad PGM magic", "P5", "P2"});
  expect_pgm_error("", {q, "bad PGM magic"});
  expect_pgm_error("P5\n0 2\n255\n", {q, "width", "is 0", "1.."});
  expect_pgm_error("P5\n-3 2\n255\n", {q, "width", "-3"});
  expect_pgm_error("P5\n2 x2\n255\n", {q, "height", "'x2'", "not a number"});
  expect_pgm_error("P5\n2 0\n255\n", {q, "height", "is 0"});
  expect_pgm_error("P5\n2 2\n0\n", {q, "maxval", "1..65535"});
  expect_pgm_error("P5\n2 2\n70000\n", {q, "maxval", "70000", "1..65535"});
  expect_pgm_error("P5\n2 2\n", {q, "truncated PGM header", "maxval"});
  expect_pgm_error("P5\n4 3\n255\n12345", {q, "truncated PGM pixel block", "12 bytes", "found 5"});
  expect_pgm_error("P5\n2 2 65535\n123456", {q, "truncated PGM pixel block", "8 bytes", "found 6"});
  expect_pgm_error("P5\n2 2\n255", {q, "truncated PGM pixel block", "found 0"});
  expect_pgm_error("P2\n2 2\n255\n1 2 3\n",
                   {q, "truncated PGM pixel block", "4 samples", "found 3"});
  // A header promising 40000 x 40000 pixels over 10 data bytes is refused before 3.2 GB are
  // allocated for them.
  expect_pgm_error("P5\n40000 40000\n255\n0123456789",
                   {q, "truncated PGM pixel block", "1600000000 bytes", "found 10"});
  expect_pgm_error("P2\n40000 40000\n255\n1 2 3 4 5\n",
                   {q, "truncated PGM pixel block", "need at least 3199999999 bytes"});
  expect_pgm_error("P2\n2 2\n255\n1 2 x 4\n", {q, "sample 2", "'x'"});
  expect_pgm_error("P2\n2 2\n15\n1 2 16 4\n", {q, "row 1, column 0", "16", "maxval 15"});
  expect_pgm_error("P5 2 1 100\n\x01\x65", {q, "row 0, column 1", "101", "maxval 100"});
}

TEST_F(RosMapTest, OxfordIhmMap) {
  const std::string p = std::string(RHAP_SOURCE_DIR) + "/data/oxford_ihm_map/map.yaml";
  const RosMap m = read_ros_map(p);
  EXPECT_EQ(m.occupancy.size(), Vec2i(256, 256));
  EXPECT_DOUBLE_EQ(m.resolution_m, 0.05);
  EXPECT_DOUBLE_EQ(m.origin[0], -6.425);
  EXPECT_DOUBLE_EQ(m.origin[1], -6.425);
  EXPECT_NEAR(m.occupancy.geometry().origin_m[0], -6.4, 1e-12);
  EXPECT_NEAR(m.occupancy.geometry().origin_m[1], -6.4, 1e-12);
  EXPECT_EQ(grid::count_occupied(m.occupancy), 1817);  // the README's count of value-0 pixels
  // Cross-check against the raw pixels: occupied ⇔ 0, unknown ⇔ 205, free ⇔ 254.
  const GrayImage img = read_pgm(m.image_path);
  int64_t zeros = 0, unknown = 0;
  for (uint16_t v : img.samples) {
    zeros += v == 0;
    unknown += v == 205;
  }
  EXPECT_EQ(zeros, 1817);
  EXPECT_EQ(grid::count_occupied(m.unknown_mask), unknown);
  const RosMap mo = read_ros_map(p, RosMapOptions{.unknown_is_occupied = true});
  EXPECT_EQ(grid::count_occupied(mo.occupancy), 1817 + unknown);
}

}  // namespace
}  // namespace rhap::io
