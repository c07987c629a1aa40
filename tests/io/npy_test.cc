// Tests for rhap::io .npy reading/writing: round trips for every dtype and rank, hand-crafted
// headers (version 2.0, bool, every error case) and files written by real NumPy when available.
#include "rhap/io/npy.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "rhap/core/error.h"
#include "rhap/core/memory_limit.h"
#include "support/temp_dir.h"

namespace rhap::io {
namespace {

namespace fs = std::filesystem;

// A fresh directory per test, removed afterwards.
class NpyTest : public test::TempDirTest {
 public:
 protected:
};

// Bytes of a .npy file with the given version and header dict, padded to 64 bytes, then `body`.
std::string craft_npy(int major, int minor, const std::string& dict, const std::string& body) {
  const size_t prefix = major == 1 ? 10 : 12;
  std::string header = dict;
  const size_t total = prefix + header.size() + 1;
  header.append((total + 63) / 64 * 64 - total, ' ');
  header += '\n';
  std::string out = "\x93NUMPY";
  out += static_cast<char>(major);
  out += static_cast<char>(minor);
  const uint64_t len = header.size();
  for (size_t i = 0; i < prefix - 8; ++i) out += static_cast<char>((len >> (8 * i)) & 0xff);
  return out + header + body;
}

void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Expects `fn` to throw rhap::Error whose message contains every one of `parts`.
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

template <typename T>
std::vector<T> ramp(int64_t n) {
  std::vector<T> v(static_cast<size_t>(n));
  for (int64_t i = 0; i < n; ++i) {
    if constexpr (std::is_floating_point_v<T>) {
      v[i] = static_cast<T>(0.25 * static_cast<double>(i) - 3.125);
    } else if constexpr (std::is_same_v<T, int32_t>) {
      v[i] = static_cast<int32_t>(i * 1000003 - 70000000);
    } else {
      v[i] = static_cast<T>((i * 37) & 0xff);
    }
  }
  return v;
}

template <typename T>
void round_trip_all_ranks(const NpyTest& t, const std::string& tag) {
  const std::vector<std::vector<int64_t>> shapes = {{7}, {3, 5}, {2, 3, 4}, {1, 1, 1}, {0}};
  for (const auto& shape : shapes) {
    int64_t n = 1;
    for (int64_t s : shape) n *= s;
    const auto values = ramp<T>(n);
    const std::string p =
        t.path(tag + "_" + std::to_string(shape.size()) + "_" + std::to_string(n) + ".npy");
    write_npy(p, make_npy(shape, values));
    // The data starts at a multiple of 64 bytes and the file has exactly header + data.
    const std::string raw = read_file(p);
    ASSERT_GE(raw.size(), 10u);
    EXPECT_EQ(raw[6], 1) << "version 1.0 expected";
    const size_t header_len = static_cast<unsigned char>(raw[8]) |
                              (static_cast<size_t>(static_cast<unsigned char>(raw[9])) << 8);
    EXPECT_EQ((10 + header_len) % 64, 0u);
    EXPECT_EQ(raw.size(), 10 + header_len + values.size() * sizeof(T));
    EXPECT_EQ(raw[10 + header_len - 1], '\n');

    const NpyArray back = read_npy(p);
    EXPECT_EQ(back.dtype, npy_dtype_of<T>());
    EXPECT_EQ(back.shape, shape);
    EXPECT_EQ(npy_values<T>(back, p), values);
  }
}

TEST_F(NpyTest, RoundTripEveryDtypeAndRank) {
  round_trip_all_ranks<uint8_t>(*this, "u8");
  round_trip_all_ranks<int32_t>(*this, "i32");
  round_trip_all_ranks<float>(*this, "f32");
  round_trip_all_ranks<double>(*this, "f64");
}

TEST_F(NpyTest, RoundTripSpecialFloatValues) {
  const std::vector<double> v = {std::numeric_limits<double>::infinity(),
                                 -std::numeric_limits<double>::infinity(),
                                 std::numeric_limits<double>::denorm_min(), -0.0, 1e308};
  write_npy(path("s.npy"), make_npy<double>({5}, v));
  const auto back = npy_values<double>(read_npy(path("s.npy")), "s");
  ASSERT_EQ(back.size(), v.size());
  for (size_t i = 0; i < v.size(); ++i) {
    EXPECT_EQ(std::memcmp(&back[i], &v[i], sizeof(double)), 0) << i;
  }
}

TEST_F(NpyTest, GridRoundTripReversesShape) {
  const auto g3 = grid::GridGeometry3::make(Vec3i(4, 3, 2), Vec3(-1.0, 0.5, 0.25), 0.1);
  grid::Grid3<float> grid3(g3);
  for (int64_t i = 0; i < grid3.count(); ++i) grid3[i] = static_cast<float>(i) * 0.5f;
  const NpyArray a3 = grid_to_npy(grid3);
  EXPECT_EQ(a3.shape, (std::vector<int64_t>{2, 3, 4}));  // (nz, ny, nx)
  EXPECT_EQ(a3.dtype, "float32");
  write_npy_grid(path("g3.npy"), grid3);

  grid::GridGeometry3 no_size;
  no_size.origin_m = g3.origin_m;
  no_size.voxel_size_m = g3.voxel_size_m;
  const auto back3 = read_npy_grid<float, 3>(path("g3.npy"), no_size);
  EXPECT_EQ(back3.geometry(), g3);
  EXPECT_EQ(back3.values(), grid3.values());
  // Element [k][j][i] of the array is voxel (i, j, k).
  EXPECT_EQ(back3.at(Vec3i(3, 1, 1)), grid3.at(Vec3i(3, 1, 1)));
  EXPECT_EQ(back3.at(Vec3i(3, 1, 1)), npy_values<float>(a3, "a3")[1 * 12 + 1 * 4 + 3]);

  // A full geometry must agree with the file's shape.
  EXPECT_NO_THROW((read_npy_grid<float, 3>(path("g3.npy"), g3)));
  auto wrong = g3;
  wrong.size = Vec3i(2, 3, 4);
  expect_error([&] { read_npy_grid<float, 3>(path("g3.npy"), wrong); },
               {path("g3.npy"), "(2, 3, 4)", "(4, 3, 2)"});

  const auto g2 = grid::GridGeometry2::make(Vec2i(5, 2), Vec2(0.0, 0.0), 0.05);
  grid::Grid2<double> grid2(g2);
  for (int64_t i = 0; i < grid2.count(); ++i) grid2[i] = std::sqrt(static_cast<double>(i));
  write_npy_grid(path("g2.npy"), grid2);
  const NpyArray a2 = read_npy(path("g2.npy"));
  EXPECT_EQ(a2.shape, (std::vector<int64_t>{2, 5}));  // (ny, nx)
  const auto back2 = npy_to_grid<double, 2>(a2, g2, path("g2.npy"));
  EXPECT_EQ(back2.values(), grid2.values());

  grid::OccupancyGrid2 occ(g2);
  occ.at(Vec2i(4, 1)) = 1;
  write_npy_grid(path("occ.npy"), occ);
  const auto occ_back = read_npy_grid<uint8_t, 2>(path("occ.npy"), g2);
  EXPECT_EQ(occ_back.values(), occ.values());

  grid::Grid2<int32_t> labels(g2, -7);
  write_npy_grid(path("labels.npy"), labels);
  EXPECT_EQ((read_npy_grid<int32_t, 2>(path("labels.npy"), g2).values()), labels.values());
}

TEST_F(NpyTest, ReadsVersion2Header) {
  std::string body;
  const std::vector<int32_t> v = {1, -2, 3, -4, 5, -6};
  body.append(reinterpret_cast<const char*>(v.data()), v.size() * 4);
  const std::string bytes =
      craft_npy(2, 0, "{'descr': '<i4', 'fortran_order': False, 'shape': (2, 3), }", body);
  ASSERT_EQ((bytes.size() - body.size()) % 64, 0u);
  write_file(path("v2.npy"), bytes);
  const NpyArray a = read_npy(path("v2.npy"));
  EXPECT_EQ(a.dtype, "int32");
  EXPECT_EQ(a.shape, (std::vector<int64_t>{2, 3}));
  EXPECT_EQ(npy_values<int32_t>(a, "v2"), v);
}

TEST_F(NpyTest, ReadsBoolAsUint8AndToleratesHeaderVariants) {
  // Bool, double quotes, no trailing comma, keys in another order, Python-2 'L' suffixes.
  write_file(path("b.npy"), craft_npy(1, 0,
                                      "{\"shape\": (4L,), \"fortran_order\": False, "
                                      "\"descr\": \"|b1\"}",
                                      std::string("\x01\x00\x01\x01", 4)));
  const NpyArray a = read_npy(path("b.npy"));
  EXPECT_EQ(a.dtype, "uint8");
  EXPECT_EQ(npy_values<uint8_t>(a, "b"), (std::vector<uint8_t>{1, 0, 1, 1}));
  // '<u1' is as good as '|u1'.
  write_file(path("u.npy"),
             craft_npy(1, 0, "{'descr': '<u1', 'fortran_order': False, 'shape': (1,), }", "x"));
  EXPECT_EQ(read_npy(path("u.npy")).dtype, "uint8");
}

TEST_F(NpyTest, OccupancyConversionAcceptsAnyDtype) {
  const std::string p = path("f.npy");
  write_npy(p, make_npy<double>({2, 3}, {0.0, 0.5, -1.0, 0.0, -0.0, 1e-300}));
  grid::GridGeometry2 g;
  g.voxel_size_m = Vec2::Constant(0.1);
  const auto occ = npy_to_occupancy<2>(read_npy(p), g, p);
  EXPECT_EQ(occ.values(), (std::vector<uint8_t>{0, 1, 1, 0, 0, 1}));
  EXPECT_EQ(occ.size(), Vec2i(3, 2));

  const auto occ_i = npy_to_occupancy<2>(make_npy<int32_t>({1, 3}, {0, -5, 7}), g, "ints");
  EXPECT_EQ(occ_i.values(), (std::vector<uint8_t>{0, 1, 1}));
  const auto occ_u = npy_to_occupancy<3>(make_npy<uint8_t>({1, 1, 2}, {0, 255}), {}, "u8");
  EXPECT_EQ(occ_u.values(), (std::vector<uint8_t>{0, 1}));
  const auto occ_f = npy_to_occupancy<2>(make_npy<float>({1, 2}, {0.f, 2.f}), g, "f32");
  EXPECT_EQ(occ_f.values(), (std::vector<uint8_t>{0, 1}));

  const float nan = std::numeric_limits<float>::quiet_NaN();
  write_npy(path("nan.npy"), make_npy<float>({2, 2, 3}, {0, 0, 0, 0, 0, 0, 0, 0, nan, 0, 0, 0}));
  expect_error([&] { npy_to_occupancy<3>(read_npy(path("nan.npy")), {}, path("nan.npy")); },
               {path("nan.npy"), "NaN", "element 8", "[1, 0, 2]"});
}

TEST_F(NpyTest, ErrorMissingFile) {
  expect_error([&] { read_npy(path("nope.npy")); }, {path("nope.npy"), "not found"});
}

TEST_F(NpyTest, ErrorBadMagic) {
  write_file(path("bad.npy"), "PK\x03\x04 this is a zip, not npy");
  expect_error([&] { read_npy(path("bad.npy")); }, {path("bad.npy"), "magic"});
  write_file(path("short.npy"), "\x93NU");
  expect_error([&] { read_npy(path("short.npy")); }, {path("short.npy"), "magic"});
}

TEST_F(NpyTest, ErrorUnsupportedVersion) {
  const std::string dict = "{'descr': '<f8', 'fortran_order': False, 'shape': (1,), }";
  write_file(path("v3.npy"), craft_npy(3, 0, dict, std::string(8, '\0')));
  expect_error([&] { read_npy(path("v3.npy")); }, {path("v3.npy"), "version 3.0", "1.0 and 2.0"});
  write_file(path("v11.npy"), craft_npy(1, 1, dict, std::string(8, '\0')));
  expect_error([&] { read_npy(path("v11.npy")); }, {path("v11.npy"), "version 1.1"});
}

TEST_F(NpyTest, ErrorUnsupportedDtype) {
  for (const std::string descr : {"<i8", "<c16", "<u2", "|S3", "<f2", "O"}) {
    write_file(
        path("d.npy"),
        craft_npy(1, 0, "{'descr': '" + descr + "', 'fortran_order': False, 'shape': (1,), }",
                  std::string(16, '\0')));
    expect_error([&] { read_npy(path("d.npy")); },
                 {path("d.npy"), "unsupported dtype '" + descr + "'", "'<f8'", "'|u1'", "'<i4'"});
  }
  write_file(path("s.npy"), craft_npy(1, 0,
                                      "{'descr': [('a', '<f8')], 'fortran_order': False, "
                                      "'shape': (1,), }",
                                      std::string(8, '\0')));
  expect_error([&] { read_npy(path("s.npy")); }, {path("s.npy"), "structured"});
}

TEST_F(NpyTest, ErrorBigEndian) {
  write_file(path("be.npy"),
             craft_npy(1, 0, "{'descr': '>f8', 'fortran_order': False, 'shape': (1,), }",
                       std::string(8, '\0')));
  expect_error([&] { read_npy(path("be.npy")); }, {path("be.npy"), "big-endian", "little-endian"});
}

TEST_F(NpyTest, ErrorFortranOrder) {
  write_file(path("f.npy"),
             craft_npy(1, 0, "{'descr': '<f4', 'fortran_order': True, 'shape': (2, 2), }",
                       std::string(16, '\0')));
  expect_error([&] { read_npy(path("f.npy")); }, {path("f.npy"), "fortran_order", "C order"});
}

TEST_F(NpyTest, ErrorMalformedHeader) {
  const std::vector<std::string> bad = {
      "not a dict",
      "{'descr': '<f8', 'fortran_order': False, }",                       // no shape
      "{'descr': '<f8', 'fortran_order': False, 'shape': (1,), 'x': 1}",  // unknown key
      "{'descr': '<f8', 'fortran_order': False, 'shape': (1,), 'x': (1,)}",
      "{'descr': '<f8', 'fortran_order': 0, 'shape': (1,), }",
      "{'descr': '<f8', 'fortran_order': False, 'shape': (-1,), }",
      "{'descr': '<f8', 'fortran_order': False, 'shape': [1], }",
      "{'descr': '<f8', 'fortran_order': False, 'shape': (1,) ",
      "{'descr': '<f8' 'fortran_order': False, 'shape': (1,), }",
      "{'descr': '<f8', 'descr': '<f8', 'fortran_order': False, 'shape': (1,), }",
      "{'descr': '<f8', 'fortran_order': False, 'shape': (1,), } trailing",
      "{'descr': '<f8', 'fortran_order': False, 'shape': (99999999999999999999,), }",
  };
  for (const auto& dict : bad) {
    SCOPED_TRACE(dict);
    write_file(path("m.npy"), craft_npy(1, 0, dict, std::string(8, '\0')));
    expect_error([&] { read_npy(path("m.npy")); }, {path("m.npy"), "header"});
  }
  // A header length pointing past the end of the file.
  std::string bytes =
      craft_npy(1, 0, "{'descr': '<f8', 'fortran_order': False, 'shape': (1,), }", "");
  bytes[8] = '\xff';
  bytes[9] = '\x7f';
  write_file(path("len.npy"), bytes);
  expect_error([&] { read_npy(path("len.npy")); }, {path("len.npy"), "truncated header"});
}

TEST_F(NpyTest, ErrorRankAndZeroSizedAxes) {
  write_file(path("r0.npy"),
             craft_npy(1, 0, "{'descr': '<f8', 'fortran_order': False, 'shape': (), }",
                       std::string(8, '\0')));
  expect_error([&] { read_npy(path("r0.npy")); }, {path("r0.npy"), "rank 0", "1 to 3"});
  write_file(path("r4.npy"),
             craft_npy(1, 0, "{'descr': '|u1', 'fortran_order': False, 'shape': (1, 1, 1, 2), }",
                       std::string(2, '\0')));
  expect_error([&] { read_npy(path("r4.npy")); }, {path("r4.npy"), "rank 4", "1 to 3"});

  // Where a grid is expected: rank must be D and no axis may be empty.
  write_npy(path("r1.npy"), make_npy<double>({3}, {1, 2, 3}));
  expect_error([&] { read_npy_grid<double, 2>(path("r1.npy"), {}); },
               {path("r1.npy"), "rank 1", "2-D grid", "(ny, nx)"});
  expect_error([&] { npy_to_occupancy<3>(read_npy(path("r1.npy")), {}, path("r1.npy")); },
               {path("r1.npy"), "rank 1", "(nz, ny, nx)"});
  write_npy(path("z.npy"), make_npy<double>({3, 0}, {}));
  EXPECT_EQ(read_npy(path("z.npy")).count(), 0);  // a valid, empty array
  expect_error([&] { read_npy_grid<double, 2>(path("z.npy"), {}); },
               {path("z.npy"), "zero-sized axis", "(3, 0)"});
  expect_error([&] { npy_to_occupancy<2>(read_npy(path("z.npy")), {}, path("z.npy")); },
               {path("z.npy"), "zero-sized axis"});
}

TEST_F(NpyTest, ErrorDtypeMismatchForGrid) {
  write_npy(path("f.npy"), make_npy<float>({2, 2}, {1, 2, 3, 4}));
  expect_error([&] { read_npy_grid<double, 2>(path("f.npy"), {}); },
               {path("f.npy"), "float32", "float64"});
  expect_error([&] { read_npy_grid<uint8_t, 2>(path("f.npy"), {}); },
               {path("f.npy"), "float32", "uint8"});
}

TEST_F(NpyTest, ErrorTruncatedAndOverlongBody) {
  const std::string dict = "{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), }";
  write_file(path("t.npy"), craft_npy(1, 0, dict, std::string(40, '\0')));
  expect_error([&] { read_npy(path("t.npy")); },
               {path("t.npy"), "truncated", "48 bytes", "has 40"});
  write_file(path("t0.npy"), craft_npy(1, 0, dict, ""));
  expect_error([&] { read_npy(path("t0.npy")); }, {path("t0.npy"), "truncated", "48", "has 0"});
  write_file(path("long.npy"), craft_npy(1, 0, dict, std::string(50, '\0')));
  expect_error([&] { read_npy(path("long.npy")); }, {path("long.npy"), "2 unexpected bytes"});
}

TEST_F(NpyTest, ErrorMemoryLimitCheckedBeforeAllocating) {
  // A header that claims 10^12 float64 elements, with no body: the limit check must come first.
  write_file(path("huge.npy"), craft_npy(1, 0,
                                         "{'descr': '<f8', 'fortran_order': False, "
                                         "'shape': (10000, 10000, 10000), }",
                                         ""));
  expect_error([&] { read_npy(path("huge.npy")); }, {path("huge.npy"), "memory limit"});
  // A modest file over a lowered limit.
  write_npy(path("m.npy"), make_npy<double>({16, 16}, std::vector<double>(256, 1.0)));
  const uint64_t old = memory_limit_bytes();
  set_memory_limit_bytes(1024);
  try {
    expect_error([&] { read_npy(path("m.npy")); }, {path("m.npy"), "memory limit", "2048"});
  } catch (...) {
    set_memory_limit_bytes(old);
    throw;
  }
  set_memory_limit_bytes(old);
  // An element count overflowing 64 bits.
  write_file(path("ovf.npy"), craft_npy(1, 0,
                                        "{'descr': '<f8', 'fortran_order': False, "
                                        "'shape': (4294967296, 4294967296, 4), }",
                                        ""));
  expect_error([&] { read_npy(path("ovf.npy")); }, {path("ovf.npy"), "64 bits"});
}

TEST_F(NpyTest, ErrorWriting) {
  const std::string p = path("no_such_dir/sub/a.npy");
  expect_error([&] { write_npy(p, make_npy<uint8_t>({1}, {1})); },
               {p, "does not exist", path("no_such_dir/sub")});
  NpyArray bad;
  bad.dtype = "int64";
  bad.shape = {1};
  bad.bytes.resize(8);
  expect_error([&] { write_npy(path("b.npy"), bad); }, {"int64", "uint8, int32, float32, float64"});
  bad.dtype = "int32";
  expect_error([&] { write_npy(path("b.npy"), bad); }, {path("b.npy"), "4 bytes", "holds 8"});
  bad.shape = {1, 1, 1, 2};
  expect_error([&] { write_npy(path("b.npy"), bad); }, {path("b.npy"), "rank 4"});
  expect_error([&] { make_npy<float>({2, 2}, {1.f, 2.f}); }, {"(2, 2)", "4 elements", "2 values"});
}

// Files written by real NumPy (when python3 with numpy is installed), and NumPy reading ours.
TEST_F(NpyTest, ReadsFilesWrittenByNumpy) {
  if (std::system("/usr/bin/python3 -c 'import numpy' > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "/usr/bin/python3 with numpy is not available; skipping the NumPy interop test";
  }
  // Our file for NumPy to check.
  write_npy(path("ours.npy"), make_npy<float>({2, 3, 4}, ramp<float>(24)));
  const std::string script = path("gen.py");
  {
    std::ofstream py(script);
    py << "import numpy as np, os, sys\n"
       << "d = sys.argv[1]\n"
       << "np.save(os.path.join(d, 'u8.npy'), np.arange(12, dtype=np.uint8).reshape(3, 4))\n"
       << "np.save(os.path.join(d, 'i32.npy'), (np.arange(24, dtype=np.int32) * -3)"
          ".reshape(2, 3, 4))\n"
       << "np.save(os.path.join(d, 'f32.npy'), np.linspace(-1, 1, 5, dtype=np.float32))\n"
       << "np.save(os.path.join(d, 'f64.npy'), np.arange(6, dtype=np.float64).reshape(2, 3) / 7)\n"
       << "np.save(os.path.join(d, 'bool.npy'), np.array([[True, False], [False, True]]))\n"
       << "np.save(os.path.join(d, 'fortran.npy'), np.asfortranarray(np.ones((3, 4))))\n"
       << "np.save(os.path.join(d, 'bigendian.npy'), np.arange(4, dtype='>f8'))\n"
       << "np.save(os.path.join(d, 'int64.npy'), np.arange(4, dtype=np.int64))\n"
       << "a = np.load(os.path.join(d, 'ours.npy'))\n"
       << "want = (0.25 * np.arange(24) - 3.125).astype(np.float32).reshape(2, 3, 4)\n"
       << "ok = a.dtype == np.float32 and a.shape == (2, 3, 4) and np.array_equal(a, want)\n"
       << "sys.exit(0 if ok else 3)\n";
  }
  ASSERT_EQ(std::system(("/usr/bin/python3 " + script + " " + dir_.string()).c_str()), 0)
      << "NumPy failed to generate files or to read rhap's file";

  const NpyArray u8 = read_npy(path("u8.npy"));
  EXPECT_EQ(u8.dtype, "uint8");
  EXPECT_EQ(u8.shape, (std::vector<int64_t>{3, 4}));
  EXPECT_EQ(npy_values<uint8_t>(u8, "u8"),
            (std::vector<uint8_t>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}));

  const auto i32 = read_npy_grid<int32_t, 3>(path("i32.npy"), {});
  EXPECT_EQ(i32.size(), Vec3i(4, 3, 2));
  EXPECT_EQ(i32.at(Vec3i(3, 2, 1)), -3 * (1 * 12 + 2 * 4 + 3));

  const auto f32 = npy_values<float>(read_npy(path("f32.npy")), "f32");
  EXPECT_EQ(f32, (std::vector<float>{-1.f, -0.5f, 0.f, 0.5f, 1.f}));

  const auto f64 = read_npy_grid<double, 2>(path("f64.npy"), {});
  EXPECT_EQ(f64.size(), Vec2i(3, 2));
  EXPECT_DOUBLE_EQ(f64.at(Vec2i(2, 1)), 5.0 / 7.0);

  const NpyArray b = read_npy(path("bool.npy"));
  EXPECT_EQ(b.dtype, "uint8");
  EXPECT_EQ(npy_values<uint8_t>(b, "bool"), (std::vector<uint8_t>{1, 0, 0, 1}));

  expect_error([&] { read_npy(path("fortran.npy")); }, {path("fortran.npy"), "C order"});
  expect_error([&] { read_npy(path("bigendian.npy")); }, {path("bigendian.npy"), "big-endian"});
  expect_error([&] { read_npy(path("int64.npy")); }, {path("int64.npy"), "'<i8'"});
}

}  // namespace
}  // namespace rhap::io
