// rhap bench perceive [--json] [--frames N] [--backends truth,hog,dnn] [--mota-seconds S]
// [--detect-every 1,2,3] [--threads N] [--no-map-suite]: per-frame time of each stage of the RGB-D
// perception cycle at 640×480 on rendered frames, the whole cycle in Hz with the segmenter every N
// = 1, 2, 3 frames, and what N costs in MOTA.
#include <iostream>

#include "commands.h"
#include "print_report.h"
#include "rhap/perception/segmenter.h"
#include "suites/perceive_suite.h"

namespace rhap::cli {

Command add_bench_perceive(CLI::App& root) {
  CLI::App* bench = root.get_subcommand("bench");
  auto o = std::make_shared<bench::PerceiveBenchOptions>();
  auto json = std::make_shared<bool>(false);
  auto no_map_suite = std::make_shared<bool>(false);
  CLI::App* app = bench->add_subcommand(
      "perceive",
      "Per-frame time of each perception stage at 640x480 (render, segmentation by back-end, "
      "localisation, removal, tracking, static map incremental vs full) and the whole cycle in "
      "Hz with the segmenter every N = 1, 2, 3 frames, with its MOTA cost");
  app->add_flag("--json", *json, "print the results as JSON on stdout");
  app->add_option("--frames", o->frames, "measured frames per stage (after 3 warm-up frames)")
      ->capture_default_str();
  app->add_option("--backends", o->backends,
                  "segmentation back-ends, comma-separated: truth, hog, dnn (dnn is skipped with "
                  "the reason when its model files are missing; $RHAP_MODEL_DIR, `make models`)")
      ->delimiter(',')
      ->capture_default_str();
  app->add_option("--sequence", o->sequence,
                  "the perception sequence the frames are rendered from (robot camera)")
      ->capture_default_str();
  app->add_option("--mota-seconds", o->mota_seconds,
                  "seconds of back_and_forth and group scored for MOTA per N (0 = their own 20 s)")
      ->capture_default_str();
  app->add_option("--detect-every", o->detect_every,
                  "cycle: run the segmenter every N-th frame, for each N given (comma-separated)")
      ->delimiter(',')
      ->capture_default_str();
  app->add_option("--threads", o->threads, "threads (0 = all)")->capture_default_str();
  app->add_option("--model-dir", o->model_dir,
                  "folder with the dnn models (default: " + perception::default_model_dir() + ")");
  app->add_flag("--no-map-suite", *no_map_suite, "skip the box-scene map suite (map_suite.h)");
  return {app, [o, json, no_map_suite] {
            o->map_suite = !*no_map_suite;
            o->progress = [](const std::string& w) { std::cerr << "bench: " << w << "\n"; };
            const bench::PerceiveBenchReport r = bench::run_perceive_bench(*o);
            return print_report(r, *json);
          }};
}

}  // namespace rhap::cli
