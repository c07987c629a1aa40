#include "rhap/io/ros_map.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "rhap/core/error.h"
#include "rhap/core/memory_limit.h"
#include "rhap/io/image_codec.h"

namespace rhap::io {

namespace fs = std::filesystem;

namespace {

constexpr const char* kAllowedKeys =
    "image, resolution, origin, negate, occupied_thresh, free_thresh, mode";

// Whole file into memory, after checking its size against the memory limit.
std::string slurp(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path + ": " + what + " not found");
  if (fs::is_directory(path, ec)) throw Error(path + ": is a directory, not a " + what);
  const uint64_t size = fs::file_size(path, ec);
  if (ec) throw Error(path + ": cannot read the size of the " + what + " (" + ec.message() + ")");
  check_allocation(size, 1, path + ": " + what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the " + what + " for reading");
  std::string data(static_cast<size_t>(size), '\0');
  in.read(data.data(), static_cast<std::streamsize>(size));
  if (static_cast<uint64_t>(in.gcount()) != size) {
    throw Error(path + ": could not read the whole " + what);
  }
  return data;
}

// Whitespace- and comment-separated tokens of a PGM header (and of a P2 raster).
class PgmTokens {
 public:
  explicit PgmTokens(const std::string& data) : d_(data) {}
  // Next token, or empty at the end of the data.
  std::string next() {
    skip();
    const size_t start = i_;
    while (i_ < d_.size() && !is_space(d_[i_]) && d_[i_] != '#') ++i_;
    return d_.substr(start, i_ - start);
  }
  size_t pos() const { return i_; }
  void set_pos(size_t p) { i_ = p; }
  const std::string& data() const { return d_; }

 private:
  static bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
  }
  void skip() {
    while (i_ < d_.size()) {
      if (is_space(d_[i_])) {
        ++i_;
      } else if (d_[i_] == '#') {
        while (i_ < d_.size() && d_[i_] != '\n' && d_[i_] != '\r') ++i_;
      } else {
        break;
      }
    }
  }
  const std::string& d_;
  size_t i_ = 0;
};

// A positive header integer (width, height, maxval) with errors naming the field.
int64_t pgm_header_int(const std::string& token, const std::string& field, const std::string& path,
                       int64_t max_value) {
  if (token.empty()) {
    throw Error(path + ": truncated PGM header: the " + field + " is missing");
  }
  int64_t v = 0;
  const char* b = token.data();
  const char* e = b + token.size();
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (ec == std::errc::result_out_of_range) {
    throw Error(path + ": PGM " + field + " '" + token + "' is too large (at most " +
                std::to_string(max_value) + ")");
  }
  if (ec != std::errc() || ptr != e) {
    throw Error(path + ": PGM " + field + " '" + token + "' is not a number");
  }
  if (v < 1 || v > max_value) {
    throw Error(path + ": PGM " + field + " is " + std::to_string(v) + "; allowed: 1.." +
                std::to_string(max_value));
  }
  return v;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// A PNG map image (8- or 16-bit, grey or colour, with or without alpha).
GrayImage read_png_map(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path + ": map image not found");
  cv::Mat m;
  try {
    m = read_png(path);
  } catch (const Error& e) {
    throw Error(std::string(e.what()) + "; map images are PGM (P5/P2) or PNG");
  }
  if (m.dims != 2 || (m.depth() != CV_8U && m.depth() != CV_16U)) {
    throw Error(path + ": map image must be 8- or 16-bit unsigned (got OpenCV depth " +
                std::to_string(m.depth()) + ")");
  }
  const int ch = m.channels();
  GrayImage img;
  img.width = m.cols;
  img.height = m.rows;
  img.maxval = m.depth() == CV_8U ? 255 : 65535;
  check_allocation(static_cast<uint64_t>(img.width) * static_cast<uint64_t>(img.height), 2,
                   path + ": map image samples");
  img.samples.resize(static_cast<size_t>(img.width * img.height));
  // Grey (+alpha): the grey channel; colour (+alpha): the mean of the three colour channels.
  const int colour = ch >= 3 ? 3 : 1;
  for (int r = 0; r < m.rows; ++r) {
    for (int c = 0; c < m.cols; ++c) {
      uint32_t sum = 0;
      for (int k = 0; k < colour; ++k) {
        sum += m.depth() == CV_8U ? m.ptr<uint8_t>(r)[c * ch + k] : m.ptr<uint16_t>(r)[c * ch + k];
      }
      img.samples[static_cast<size_t>(r) * img.width + c] = static_cast<uint16_t>(sum / colour);
    }
  }
  return img;
}

// Reads one YAML scalar as a double; errors name the key and the file.
double yaml_number(const YAML::Node& n, const std::string& key, const std::string& path) {
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw Error(path + ": '" + key + "' must be a number" +
                (n.IsScalar() ? ", got '" + n.Scalar() + "'" : ""));
  }
  if (!std::isfinite(v)) throw Error(path + ": '" + key + "' must be finite, got " + n.Scalar());
  return v;
}

// ---- read_ros_map's steps ----

// The map YAML's root; throws when the file is missing, is not YAML or is not a mapping.
YAML::Node load_map_yaml(const std::string& yaml_path) {
  std::error_code ec;
  if (!fs::exists(yaml_path, ec)) throw Error(yaml_path + ": map YAML file not found");
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::Exception& e) {
    throw Error(yaml_path + ": malformed YAML: " + e.what());
  }
  if (!root.IsMap()) {
    throw Error(yaml_path + ": a map YAML must be a mapping of keys (" + kAllowedKeys + ")");
  }
  return root;
}

// `resolution` in metres per pixel, within [0.1 mm, 100 m]: beyond, distances underflow to 0 or
// overflow to infinity.
double yaml_resolution_m(const YAML::Node& v, const std::string& yaml_path) {
  const double resolution_m = yaml_number(v, "resolution", yaml_path);
  if (!(resolution_m >= 1e-4 && resolution_m <= 100.0)) {
    throw Error(yaml_path + ": 'resolution' is " + v.Scalar() +
                "; it must lie in [0.0001, 100] (metres per pixel)");
  }
  return resolution_m;
}

// `origin` [x, y, yaw] of the lower-left corner; the yaw must be 0 (no rotated maps).
Vec3 yaml_origin(const YAML::Node& v, const std::string& yaml_path) {
  if (!v.IsSequence() || v.size() != 3) {
    throw Error(yaml_path + ": 'origin' must be a list [x, y, yaw] of 3 numbers");
  }
  Vec3 origin;
  for (int k = 0; k < 3; ++k) origin[k] = yaml_number(v[k], "origin", yaml_path);
  if (origin[2] != 0.0) {
    throw Error(yaml_path + ": origin yaw is " + v[2].Scalar() +
                " rad; rotated maps are not supported (yaw must be 0)");
  }
  return origin;
}

// `negate`: 0 or 1, written as an integer or as a boolean.
bool yaml_negate(const YAML::Node& v, const std::string& yaml_path) {
  int n = -1;
  try {
    n = v.as<int>();
  } catch (const YAML::Exception&) {
    try {
      n = v.as<bool>() ? 1 : 0;
    } catch (const YAML::Exception&) {
      n = -1;
    }
  }
  if (n != 0 && n != 1) {
    throw Error(yaml_path + ": 'negate' must be 0 or 1" +
                (v.IsScalar() ? ", got '" + v.Scalar() + "'" : ""));
  }
  return n == 1;
}

// `mode`: "trinary" or "raw"; "scale" is refused with its reason.
std::string yaml_mode(const YAML::Node& v, const std::string& yaml_path) {
  const std::string mode = v.IsScalar() ? v.Scalar() : "";
  if (mode == "scale") {
    throw Error(yaml_path + ": mode 'scale' is not supported (it yields graded costs, rhap " +
                "needs occupied/free/unknown); use 'trinary' or 'raw'");
  }
  if (mode != "trinary" && mode != "raw") {
    throw Error(yaml_path + ": 'mode' must be 'trinary' or 'raw'" +
                (v.IsScalar() ? ", got '" + v.Scalar() + "'" : ""));
  }
  return mode;
}

// The map YAML's keys as read (the image name unresolved), and which required keys were seen.
struct MapYaml {
  RosMap map;
  std::string image;
  bool have_image = false, have_resolution = false, have_origin = false;
};

// Reads one key of the map YAML into `out`; an unknown key is an error.
void read_map_key(const std::string& key, const YAML::Node& v, const std::string& yaml_path,
                  MapYaml* out) {
  RosMap& map = out->map;
  if (key == "image") {
    if (!v.IsScalar() || v.Scalar().empty()) {
      throw Error(yaml_path + ": 'image' must be a non-empty file name");
    }
    out->image = v.Scalar();
    out->have_image = true;
  } else if (key == "resolution") {
    map.resolution_m = yaml_resolution_m(v, yaml_path);
    out->have_resolution = true;
  } else if (key == "origin") {
    map.origin = yaml_origin(v, yaml_path);
    out->have_origin = true;
  } else if (key == "negate") {
    map.negate = yaml_negate(v, yaml_path);
  } else if (key == "occupied_thresh") {
    map.occupied_thresh = yaml_number(v, key, yaml_path);
  } else if (key == "free_thresh") {
    map.free_thresh = yaml_number(v, key, yaml_path);
  } else if (key == "mode") {
    map.mode = yaml_mode(v, yaml_path);
  } else {
    throw Error(yaml_path + ": unknown key '" + key + "'; allowed keys: " + kAllowedKeys);
  }
}

// Every key of the map YAML in file order, then the required keys and
// 0 ≤ free_thresh ≤ occupied_thresh ≤ 1.
MapYaml read_map_keys(const YAML::Node& root, const std::string& yaml_path) {
  MapYaml out;
  for (const auto& kv : root) {
    std::string key;
    try {
      key = kv.first.as<std::string>();
    } catch (const YAML::Exception&) {
      throw Error(yaml_path + ": map YAML keys must be strings; allowed: " + kAllowedKeys);
    }
    read_map_key(key, kv.second, yaml_path, &out);
  }
  if (!out.have_image) throw Error(yaml_path + ": missing required key 'image' (the map's image)");
  if (!out.have_resolution) {
    throw Error(yaml_path + ": missing required key 'resolution' (m/pixel)");
  }
  if (!out.have_origin) throw Error(yaml_path + ": missing required key 'origin' [x, y, yaw]");
  const RosMap& map = out.map;
  if (!(0.0 <= map.free_thresh && map.free_thresh <= map.occupied_thresh &&
        map.occupied_thresh <= 1.0)) {
    throw Error(yaml_path + ": thresholds free_thresh " + format_exact(map.free_thresh) +
                " and occupied_thresh " + format_exact(map.occupied_thresh) +
                " must satisfy 0 <= free_thresh <= occupied_thresh <= 1");
  }
  return out;
}

// Resolves `image` against the YAML's folder into map->image_path and reads it; mode 'raw' needs
// an 8-bit image.
GrayImage read_map_image(const std::string& yaml_path, const std::string& image, RosMap* map) {
  fs::path img_path(image);
  if (img_path.is_relative()) img_path = fs::path(yaml_path).parent_path() / img_path;
  map->image_path = img_path.string();
  std::error_code ec;
  if (!fs::exists(img_path, ec)) {
    throw Error(yaml_path + ": map image " + map->image_path + " (key 'image') not found");
  }
  GrayImage img = read_gray_image(map->image_path);
  if (map->mode == "raw" && img.maxval != 255) {
    throw Error(map->image_path + ": mode 'raw' needs an 8-bit image (maxval 255), this one has " +
                "maxval " + std::to_string(img.maxval));
  }
  return img;
}

// Occupancy probability p of sample v at image row r, column c, or `unknown`: raw mode reads
// v ≤ 100 as percent and 255 as unknown; trinary mode p = (maxval − v)/maxval (v/maxval negated).
double pixel_occupancy(const RosMap& map, int v, double maxval, int64_t r, int64_t c,
                       bool* unknown) {
  *unknown = false;
  if (map.mode != "raw") return map.negate ? v / maxval : (maxval - v) / maxval;
  const int raw = map.negate ? 255 - v : v;
  if (raw == 255) {
    *unknown = true;
    return 0.0;
  }
  if (raw <= 100) return raw / 100.0;
  throw Error(map.image_path + ": pixel at row " + std::to_string(r) + ", column " +
              std::to_string(c) + " has raw value " + std::to_string(raw) +
              "; mode 'raw' allows 0..100 (occupancy percent) and 255 (unknown)");
}

// The occupancy grid and unknown mask from the image (row r is grid y index height − 1 − r):
// p > occupied_thresh occupied, p < free_thresh free, otherwise (or raw 255) unknown.
void fill_map_grids(const GrayImage& img, const std::string& yaml_path,
                    const RosMapOptions& options, RosMap* map) {
  const auto g = grid::GridGeometry2::make(
      Vec2i(img.width, img.height),
      Vec2(map->origin[0], map->origin[1]) + Vec2::Constant(0.5 * map->resolution_m),
      map->resolution_m, yaml_path);
  map->occupancy = grid::OccupancyGrid2(g, 0);
  map->unknown_mask = grid::Grid2<uint8_t>(g, 0);
  const double maxval = img.maxval;
  const uint8_t unknown_value = options.unknown_is_occupied ? 1 : 0;
  for (int64_t r = 0; r < img.height; ++r) {
    for (int64_t c = 0; c < img.width; ++c) {
      const int v = img.samples[static_cast<size_t>(r * img.width + c)];
      const Vec2i idx(c, img.height - 1 - r);
      bool unknown = false;
      const double p = pixel_occupancy(*map, v, maxval, r, c, &unknown);
      uint8_t occ = 0;
      if (!unknown && p > map->occupied_thresh) {
        occ = 1;
      } else if (unknown || !(p < map->free_thresh)) {
        map->unknown_mask.at(idx) = 1;
        occ = unknown_value;
      }
      map->occupancy.at(idx) = occ;
    }
  }
}

}  // namespace

GrayImage read_gray_image(const std::string& path) {
  return lower(fs::path(path).extension().string()) == ".pgm" ? read_pgm(path) : read_png_map(path);
}

GrayImage read_pgm(const std::string& path) {
  const std::string data = slurp(path, "PGM image");
  if (data.size() < 2 || data[0] != 'P' || (data[1] != '5' && data[1] != '2')) {
    throw Error(path + ": bad PGM magic '" + data.substr(0, std::min<size_t>(2, data.size())) +
                "'; allowed: 'P5' (binary) or 'P2' (ascii)");
  }
  const bool binary = data[1] == '5';
  PgmTokens tok(data);
  tok.set_pos(2);
  GrayImage img;
  constexpr int64_t kMaxSide = std::numeric_limits<int32_t>::max();
  img.width = pgm_header_int(tok.next(), "width", path, kMaxSide);
  img.height = pgm_header_int(tok.next(), "height", path, kMaxSide);
  img.maxval = static_cast<int>(pgm_header_int(tok.next(), "maxval", path, 65535));
  const uint64_t n = static_cast<uint64_t>(img.width) * static_cast<uint64_t>(img.height);
  check_allocation(n, sizeof(uint16_t),
                   path + ": PGM image of " + std::to_string(img.width) + "x" +
                       std::to_string(img.height) + " pixels");
  auto check_sample = [&](uint64_t i, uint32_t v) {
    if (v > static_cast<uint32_t>(img.maxval)) {
      throw Error(path + ": PGM pixel at row " + std::to_string(i / img.width) + ", column " +
                  std::to_string(i % img.width) + " is " + std::to_string(v) + ", above maxval " +
                  std::to_string(img.maxval));
    }
  };
  if (binary) {
    // Exactly one whitespace character separates maxval from the raster.
    size_t p = tok.pos();
    if (p >= data.size()) {
      throw Error(path + ": truncated PGM pixel block: expected " +
                  std::to_string(n * (img.maxval < 256 ? 1 : 2)) + " bytes, found 0");
    }
    ++p;
    const uint64_t bps = img.maxval < 256 ? 1 : 2;
    const uint64_t expected = n * bps;
    const uint64_t actual = data.size() - p;
    if (actual < expected) {
      throw Error(path + ": truncated PGM pixel block: " + std::to_string(img.width) + "x" +
                  std::to_string(img.height) + " pixels of " + std::to_string(bps) +
                  " byte(s) need " + std::to_string(expected) + " bytes, found " +
                  std::to_string(actual));
    }
    img.samples.resize(static_cast<size_t>(n));  // only once the file holds them all
    const auto* raster = reinterpret_cast<const unsigned char*>(data.data() + p);
    for (uint64_t i = 0; i < n; ++i) {
      const uint32_t v =
          bps == 1 ? raster[i] : (static_cast<uint32_t>(raster[2 * i]) << 8) | raster[2 * i + 1];
      check_sample(i, v);
      img.samples[i] = static_cast<uint16_t>(v);
    }
  } else {
    // Every ascii sample takes a digit and a separator: a header promising more than the file
    // can hold is refused before the image is allocated.
    const uint64_t left = data.size() > tok.pos() ? data.size() - tok.pos() : 0;
    if (left + 1 < 2 * n) {
      throw Error(path + ": truncated PGM pixel block: " + std::to_string(img.width) + "x" +
                  std::to_string(img.height) + " samples need at least " +
                  std::to_string(2 * n - 1) + " bytes, found " + std::to_string(left));
    }
    img.samples.resize(static_cast<size_t>(n));
    for (uint64_t i = 0; i < n; ++i) {
      const std::string t = tok.next();
      if (t.empty()) {
        throw Error(path + ": truncated PGM pixel block: expected " + std::to_string(n) +
                    " samples, found " + std::to_string(i));
      }
      uint32_t v = 0;
      const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
      if (ec != std::errc() || ptr != t.data() + t.size()) {
        throw Error(path + ": PGM sample " + std::to_string(i) + " '" + t +
                    "' is not a non-negative integer");
      }
      check_sample(i, v);
      img.samples[i] = static_cast<uint16_t>(v);
    }
  }
  return img;
}

void write_pgm(const std::string& path, const GrayImage& image) {
  if (image.width < 1 || image.height < 1 ||
      image.samples.size() != static_cast<size_t>(image.width * image.height)) {
    throw Error(path + ": cannot write a PGM of " + std::to_string(image.width) + "x" +
                std::to_string(image.height) + " pixels with " +
                std::to_string(image.samples.size()) + " samples");
  }
  std::string raster(image.samples.size(), '\0');
  for (size_t i = 0; i < image.samples.size(); ++i) {
    if (image.samples[i] > 255) {
      throw Error(path + ": cannot write sample " + std::to_string(image.samples[i]) +
                  " to an 8-bit PGM (allowed 0..255)");
    }
    raster[i] = static_cast<char>(image.samples[i]);
  }
  write_file_atomically(path, [&](const std::string& temp) {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot open the file for writing");
    out << "P5\n# written by rhap\n" << image.width << " " << image.height << "\n255\n";
    out.write(raster.data(), static_cast<std::streamsize>(raster.size()));
    out.close();
    if (!out) throw Error(path + ": write failed (disk full or no permission?)");
  });
}

RosMap read_ros_map(const std::string& yaml_path, const RosMapOptions& options) {
  const YAML::Node root = load_map_yaml(yaml_path);
  MapYaml parsed = read_map_keys(root, yaml_path);
  RosMap map = std::move(parsed.map);
  const GrayImage img = read_map_image(yaml_path, parsed.image, &map);
  fill_map_grids(img, yaml_path, options, &map);
  return map;
}

void write_ros_map(const std::string& yaml_path, const grid::OccupancyGrid2& occupancy,
                   const grid::Grid2<uint8_t>* unknown_mask) {
  OutputFiles out;
  write_ros_map(out, yaml_path, occupancy, unknown_mask);
  out.commit();
}

void write_ros_map(OutputFiles& files, const std::string& yaml_path,
                   const grid::OccupancyGrid2& occupancy,
                   const grid::Grid2<uint8_t>* unknown_mask) {
  const auto& g = occupancy.geometry();
  if (occupancy.empty()) throw Error(yaml_path + ": cannot write an empty occupancy grid");
  const double res = g.voxel_size_m[0];
  if (std::abs(g.voxel_size_m[1] - res) > 1e-12 * res) {
    throw Error(yaml_path + ": a ROS map needs square pixels; the grid's voxel is " +
                format_exact(g.voxel_size_m[0]) + " x " + format_exact(g.voxel_size_m[1]) + " m");
  }
  if (unknown_mask != nullptr && !(unknown_mask->geometry() == g)) {
    throw Error(yaml_path + ": the unknown mask's geometry (" + describe(unknown_mask->geometry()) +
                ") differs from the occupancy grid's (" + describe(g) + ")");
  }
  const fs::path yp(yaml_path);
  const fs::path dir = yp.parent_path();
  const std::string yaml_temp = files.add(yaml_path);
  const std::string image_name = yp.stem().string() + ".pgm";
  const std::string image_path = (dir / image_name).string();

  GrayImage img;
  img.width = g.size[0];
  img.height = g.size[1];
  img.maxval = 255;
  img.samples.resize(static_cast<size_t>(img.width * img.height));
  for (int64_t r = 0; r < img.height; ++r) {
    for (int64_t c = 0; c < img.width; ++c) {
      const Vec2i idx(c, img.height - 1 - r);
      uint16_t v = occupancy.at(idx) != 0 ? 0 : 254;
      if (unknown_mask != nullptr && unknown_mask->at(idx) != 0) v = 205;
      img.samples[static_cast<size_t>(r * img.width + c)] = v;
    }
  }
  files.write(image_path, [&](const std::string& temp) { write_pgm(temp, img); });

  std::string quoted = "'";
  for (char ch : image_name) {
    quoted += ch;
    if (ch == '\'') quoted += '\'';
  }
  quoted += "'";
  const Vec2 corner = g.origin_m - Vec2::Constant(0.5 * res);
  std::ofstream out(yaml_temp, std::ios::trunc);
  if (!out) throw Error(yaml_path + ": cannot open the file for writing");
  out << "image: " << quoted << "\n"
      << "resolution: " << format_exact(res) << "\n"
      << "origin: [" << format_exact(corner[0]) << ", " << format_exact(corner[1]) << ", 0.0]\n"
      << "negate: 0\n"
      << "occupied_thresh: 0.65\n"
      << "free_thresh: 0.196\n"
      << "mode: trinary\n";
  out.close();
  if (!out) throw Error(yaml_path + ": write failed (disk full or no permission?)");
}

}  // namespace rhap::io
