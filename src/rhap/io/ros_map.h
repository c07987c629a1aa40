#pragma once
// ROS map_server maps: a YAML file (image, resolution, origin [x, y, yaw], negate,
// occupied_thresh, free_thresh, mode) next to a grey image. Trinary semantics: with v a pixel and
// maxval the image's largest value, p = (maxval − v)/maxval (v/maxval when negate = 1);
// p > occupied_thresh → occupied, p < free_thresh → free, otherwise unknown.
// Geometry: image row r is grid y index (height − 1 − r), column c is x index c. The ROS origin is
// the lower-left corner of the lower-left pixel, so rhap's origin_m (centre of voxel 0) is
// origin_xy + resolution/2.
#include <cstdint>
#include <string>
#include <vector>

#include "rhap/core/types.h"
#include "rhap/grid/grid.h"
#include "rhap/io/output_files.h"

namespace rhap::io {

struct RosMapOptions {
  // How unknown pixels enter RosMap::occupancy: true → occupied (1), false → free (0). Either
  // way RosMap::unknown_mask marks them with 1.
  bool unknown_is_occupied = false;
};

struct RosMap {
  grid::OccupancyGrid2 occupancy;     // 1 occupied, 0 free (unknown per RosMapOptions)
  grid::Grid2<uint8_t> unknown_mask;  // 1 where the map is unknown, 0 elsewhere; same geometry
  std::string image_path;             // the image file, resolved against the YAML's folder
  double resolution_m = 0.0;          // edge of one pixel
  Vec3 origin = Vec3::Zero();         // as in the YAML: x_m, y_m of the lower-left corner, yaw_rad
  bool negate = false;                // as in the YAML (0/1)
  double occupied_thresh = 0.65;      // as in the YAML
  double free_thresh = 0.196;         // as in the YAML
  std::string mode = "trinary";       // "trinary" or "raw"
};

// Reads a map_server YAML and its image. YAML keys: image (required; relative to the YAML's
// folder unless absolute), resolution (required, finite > 0), origin [x, y, yaw] (required; yaw
// must be 0: rotated maps are not supported), negate (0/1, default 0), occupied_thresh (default
// 0.65), free_thresh (default 0.196), mode ("trinary" default, or "raw": v ≤ 100 is the occupancy
// percent compared against the thresholds, 255 unknown; "scale" is rejected). Any other key is an
// error. Images: PGM P5/P2 (maxval 1..65535) read by rhap; other extensions through OpenCV
// (8- or 16-bit; colour is averaged over its channels, alpha ignored). Throws rhap::Error naming
// the file and the problem.
RosMap read_ros_map(const std::string& yaml_path, const RosMapOptions& options = {});

// Writes `occupancy` (non-zero = occupied) as map_server YAML + binary PGM: 0 = occupied,
// 254 = free, 205 = unknown where `unknown_mask` (same geometry) is non-zero. The image is
// "<yaml stem>.pgm" in the YAML's folder; origin = origin_m − resolution/2, yaw 0, negate 0,
// thresholds 0.65 / 0.196. The grid's voxel must be square. Throws rhap::Error naming the path when
// its directory does not exist or a file cannot be written; a failed write leaves neither file.
void write_ros_map(const std::string& yaml_path, const grid::OccupancyGrid2& occupancy,
                   const grid::Grid2<uint8_t>* unknown_mask = nullptr);
// The same, as two more files of a set of outputs (the files appear on files.commit()).
void write_ros_map(OutputFiles& files, const std::string& yaml_path,
                   const grid::OccupancyGrid2& occupancy,
                   const grid::Grid2<uint8_t>* unknown_mask = nullptr);

// A grey image as read from disk: row 0 is the top row; samples in row-major order.
struct GrayImage {
  int64_t width = 0;
  int64_t height = 0;
  int maxval = 255;               // largest possible sample (255 for 8-bit, up to 65535)
  std::vector<uint16_t> samples;  // width * height, each <= maxval
};

// Reads a PGM (P5 binary or P2 ascii, '#' comments, maxval 1..65535; 16-bit P5 samples are
// big-endian). Throws rhap::Error naming the file on bad magic, bad width/height/maxval, samples
// above maxval, or a truncated pixel block (saying expected vs actual).
GrayImage read_pgm(const std::string& path);

// Reads a grey image: a .pgm file by read_pgm, anything else as a PNG (io/image_codec.h; 8- or
// 16-bit; colour averaged over its channels, alpha ignored). Throws rhap::Error naming the file
// (other formats: "map images are PGM (P5/P2) or PNG").
GrayImage read_gray_image(const std::string& path);

// Writes an 8-bit binary PGM (P5, maxval 255); samples above 255 are an error.
void write_pgm(const std::string& path, const GrayImage& image);

}  // namespace rhap::io
