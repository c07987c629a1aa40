#pragma once
// Readers for pedestrian datasets and their side files. A track sample (id, t, x, y) becomes
// t_s = frame · frame_period_s for frame-numbered formats. Every reader checks, and names the
// file and 1-based line on failure: missing or extra columns, non-numeric or non-finite fields,
// non-integer ids, and per track:
//   * the same (id, t) twice — identical positions are kept once, conflicting ones throw;
//   * a time earlier than that track's previous row — throws (rows are never re-sorted, since in
//     these frame-ordered formats a step back in time means a corrupt or concatenated file).
// Blank lines are skipped. Tracks keep the order in which their ids first appear.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "rhap/core/types.h"
#include "rhap/prediction/protocol.h"
#include "rhap/prediction/scene.h"

namespace rhap::io {

// The dataset types live in prediction (the protocol consumes them); io only fills them.
using prediction::Dataset;
using prediction::TrackRecord;

// ATLAS / Trajnet++ ndjson: one JSON object per line. {"track": {"f": frame, "p": id, "x": m,
// "y": m}} rows are read ("scene_id" inside a track is ignored; "prediction_number" marks a
// prediction file and is rejected). The other record types of that format — "scene", "map",
// "surface", "surf_class" (THÖR semantic maps) — are skipped; any other record is an error.
Dataset read_atlas_ndjson(const std::string& path, double frame_period_s);

// ETH/UCY text (Social-GAN layout): `frame id x y` per line, tab- or space-separated.
Dataset read_eth_txt(const std::string& path, double frame_period_s);

// rhap CSV: header `t_s,id,x_m,y_m` (exactly), then one row per sample with arbitrary per-track
// timestamps in seconds. Dataset::frame_period_s is 0.
Dataset read_csv_tracks(const std::string& path);

// Writes the rhap CSV read_csv_tracks reads (times in seconds: t = frame·frame_period_s when the
// dataset is frame-numbered, i.e. times are written as stored). Rows in time order, then by id.
// Throws rhap::Error naming the path when it cannot be written.
void write_csv_tracks(const std::string& path, const Dataset& dataset);
// Writes `x y` per line, with an optional leading '#' comment line.
void write_points(const std::string& path, const std::vector<Vec2>& points,
                  const std::string& comment = "");
// Whitespace-separated `x y` per line (ATLAS destinations files). Lines starting with '#' are
// comments.
std::vector<Vec2> read_points(const std::string& path);

// Whitespace-separated `x y radius` per line (ATLAS obstacles.txt); radius must be > 0.
std::vector<prediction::PointObstacle> read_point_obstacles(const std::string& path);

// A 3×3 homography, three whitespace-separated numbers per row (ETH H.txt, pixel → world).
// Throws when it is singular (|det| ≤ 1e-12·‖H‖³).
Eigen::Matrix3d read_homography(const std::string& path);
// World point of a pixel (row, column order as the homography expects): H·[u v 1]ᵀ, dehomogenised.
Vec2 apply_homography(const Eigen::Matrix3d& H, const Vec2& uv);

// The parts of an ATLAS dataset_config_*.yaml the protocol needs. Unknown keys are rejected.
struct AtlasDatasetConfig {
  std::string name;
  double frequency_hz = 0.0;    // annotation rate of the file ("frequency")
  int annotation_interval = 1;  // file frames between annotations
  bool interpolate = true;      // fill gaps ≤ 4 s
  int smooth = 0;               // moving-average window, 0 = none
  bool downsample = false;      // ATLAS integer downsampling on
  int downsample_rate = 1;      // factor on the annotation interval
  int observation_period = 8;   // observed steps
  int prediction_horizon = 12;  // predicted steps

  // Seconds per file frame: 1 / (frequency · annotation interval).
  double frame_period_s() const { return 1.0 / (frequency_hz * annotation_interval); }
  // The protocol step: annotation interval · (downsample rate when downsampling) frames.
  double step_s() const {
    return frame_period_s() * annotation_interval * (downsample ? downsample_rate : 1);
  }
};
AtlasDatasetConfig read_atlas_dataset_config(const std::string& path);

// ProtocolParams as ATLAS runs that config: step_s(), downsample, smoothing (centred `smooth`
// points, none for 0), gap filling (max 4 s, none when interpolate is false), observation
// period, and the prediction horizon as the single horizon. Everything else keeps its default.
prediction::ProtocolParams atlas_protocol(const AtlasDatasetConfig& config);

}  // namespace rhap::io
