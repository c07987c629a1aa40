#pragma once
// Simulated runs as MCAP files that Foxglove opens (io/foxglove_log.h), one file per run, from
// the frames a run recorded (EpisodeParams::record). Topics, all in frame "map":
//   /scene        foxglove.SceneUpdate      the scenario's boxes, cylinders and walls (t = 0)
//   /map          foxglove.Grid             the static floor field (signed distance, m; t = 0)
//   /field        foxglove.Grid             the composite field at the look-ahead, per frame
//   /tf           foxglove.FrameTransforms  map → base_link (and → head_camera with images)
//   /robot        foxglove.SceneUpdate      the robot's body spheres (3-D; red in contact)
//   /people       foxglove.SceneUpdate      the people as cylinders (red while forced to yield)
//   /predictions  foxglove.SceneUpdate      each tracked person's predicted path and MAP goal
//   /plan         foxglove.PosesInFrame     the planned base path ahead
//   /events       foxglove.Log              cycle actions (re-plan, evasion, stop, …), contacts,
//                                           forced yields
//   /metrics      foxglove.Log              the run's metrics and the summary (JSON), at the end
//   /camera/rgb, /camera/depth  foxglove.RawImage  the head camera (camera_images only)
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rhap/io/mcap_writer.h"
#include "rhap/io/output_files.h"
#include "rhap/io/scenario.h"
#include "rhap/sim/episode.h"

namespace rhap::sim {

struct SimMcapParams {
  io::McapWriterParams mcap;  // compression (zstd) and chunk size
  // /field shows the predicted people this far ahead of each frame's time (0: the present).
  double lookahead_s = 1.0;
  double field_cell_m = 0.1;  // cell of /map and /field (rounded to a multiple of the voxel)
  // The cylinders of /field (the planner's, as EpisodeParams' defaults) and of /people.
  double planning_person_radius_m = 0.3;
  double radius_growth_mps = 0.1;
  double person_radius_m = 0.3;
  double person_height_m = 1.75;
  // Head-camera RGB and depth rendered from each frame's configuration and people (exact images:
  // no noise), every camera_period_s, at camera_scale × 640×480.
  bool camera_images = false;
  double camera_period_s = 1.0;
  double camera_scale = 0.5;
  // Throws rhap::Error naming the field.
  void validate() const;
};

// The file a run goes to: `path` itself for a single run, else beside it
// "<stem>-<scenario>-<method>-<seed>.mcap".
std::string sim_mcap_path(const std::string& path, const EpisodeResult& run, bool single);

// Writes one MCAP file per run (sim_mcap_path) and returns their paths. `scenarios` must hold
// each run's scenario (by name); `summary` (e.g. rhap sim's JSON) goes into every file's
// /metrics unless null. Throws rhap::Error naming the file on a write failure or a run whose
// scenario is missing. With `files` the runs are written as files of that set (they appear on
// files->commit()).
std::vector<std::string> write_sim_mcap(const std::string& path,
                                        const std::vector<io::Scenario>& scenarios,
                                        const std::vector<EpisodeResult>& runs,
                                        const nlohmann::json& summary,
                                        const SimMcapParams& params = {},
                                        io::OutputFiles* files = nullptr);

}  // namespace rhap::sim
