#pragma once
// The perception benchmark behind `rhap bench perceive`: per-frame time of each stage of the RGB-D
// perception cycle at 640×480, on frames rendered from the perception sequences
// (sim/perception_sequences.h, robot head camera, people walking in the furnished room):
//   render      — the synthetic camera (not part of perception; reported apart);
//   segment     — per back-end (truth, hog, dnn; dnn only when its models exist), with the dnn
//                 back-end's detector / selfie / mask split; ratios against truth in the same run;
//   localize    — masks → 3-D positions (localize_people), remove — dilated masks → NaN depth;
//   track       — the tracker update inside PersonPerception;
//   map         — the static map updated incrementally and recomputed in full on the same
//                 people-free depth (EDT = 3-D SDF, floor = 2-D field), plus the box-scene map
//                 suite (map_suite.h) in the same run;
//   cycle       — segment + localize + remove + track + map per frame with the segmenter run
//                 every N = 1, 2, 3 frames (Hz = 1000 / mean per-frame ms: the frames between
//                 detections are cheap), and what N costs in CLEAR-MOT MOTA/MOTP of the tracks
//                 (sim/perception_eval.h) on the back_and_forth and group sequences.
// Medians and 90th percentiles over the measured frames; the machine may be shared, so compare
// the same-run ratios rather than absolute times.
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "suites/map_suite.h"

namespace rhap::bench {

struct PerceiveBenchOptions {
  int frames = 30;                                              // measured frames per stage
  int warmup_frames = 3;                                        // frames run before measuring
  std::vector<std::string> backends = {"truth", "hog", "dnn"};  // segmentation back-ends
  std::string sequence = "group";                               // the frames' sequence (4 people)
  std::vector<int> detect_every = {1, 2, 3};                    // cycle: segmenter every N frames
  std::vector<std::string> mota_sequences = {"back_and_forth", "group"};
  double mota_seconds = 20.0;  // seconds of each MOTA sequence (0 = the sequence's own length)
  bool map_suite = true;       // also run the box-scene map suite (map_suite.h)
  int threads = 0;             // threads (0 = all available)
  std::string model_dir;       // dnn models ("" = perception::default_model_dir())
  std::function<void(const std::string&)> progress;  // called before each stage (stderr)
  // Throws rhap::Error naming the option: unknown back-end (listing the allowed ones), frames < 1,
  // warmup < 0, N < 1, mota_seconds < 0, threads < 0.
  void validate() const;
};

// Median and 90th percentile of per-frame milliseconds.
struct StageTime {
  double median_ms = 0.0;
  double p90_ms = 0.0;
  int frames = 0;
};

struct SegmenterRow {
  std::string backend;
  bool available = true;
  std::string skipped_reason;                  // why an unavailable back-end was skipped
  StageTime segment, localize, remove, track;  // PersonPerception's stages, every frame
  double people_per_frame = 0.0;               // median detections (kept masks with a position)
  double segment_vs_truth = 0.0;  // segment median / truth's segment median (0: no truth row)
  // dnn: the per-stage split (DnnSegmenter::last_timings()).
  std::optional<StageTime> dnn_detector, dnn_selfie, dnn_mask;
};

struct CycleRow {
  int detect_every = 1;
  StageTime frame;                                  // whole cycle per frame
  double mean_ms = 0.0;                             // mean per-frame cycle time
  double hz = 0.0;                                  // 1000 / mean_ms
  StageTime segment, localize, remove, track, map;  // segmented frames (track: every frame)
  double mota = 0.0, motp_m = 0.0;                  // tracks over the MOTA sequences, pooled
  std::vector<std::pair<std::string, std::pair<double, double>>> mota_by_sequence;  // MOTA, MOTP
};

struct PerceiveBenchReport {
  int threads = 1;
  int width = 640, height = 480;
  std::string sequence;
  StageTime render;
  std::vector<SegmenterRow> segmenters;
  // Static map on the rendered frames (people removed), incremental vs full, same frames.
  MapBenchRow map_incremental, map_full;
  std::optional<MapBenchReport> map_suite;  // the box-scene suite, same run
  std::string cycle_backend;                // dnn, or the best available back-end
  std::string cycle_backend_note;           // why another back-end was used, if one was
  std::vector<CycleRow> cycle;
  double mota_seconds = 0.0;
  double target_hz = 10.0;  // the target for the whole cycle with the dnn back-end
  int target_met_at = 0;    // the smallest N that reaches it with dnn (0: not met / no dnn)
};

PerceiveBenchReport run_perceive_bench(const PerceiveBenchOptions& options);
std::string format_table(const PerceiveBenchReport& report);
nlohmann::json to_json(const PerceiveBenchReport& report);

}  // namespace rhap::bench
