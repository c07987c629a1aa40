// rhap perceive eval  [--scenario NAME ...] [--backend truth|dnn|hog] [--camera robot|static]
//                     [--detect-every N] [--head] [--duration S] [--seed N] [--json]
//                     [--tracks-csv OUT.csv]
// rhap perceive predict [--camera static|robot|both] [--minutes M] [--walkers N] [--backend …]
//                       [--seed N] [--json]
// The defaults of eval and predict are sized for a first try (truth back-end, 8 s per sequence;
// one static camera for 1 min): each finishes in well under a minute on a 2-core machine. Both
// print what they will run and about how long it takes on stderr before they start.
// rhap perceive frame --scenario NAME --time S --out OUT.png [--camera …] [--labels] [--json]
// Person perception on rendered sequences modelled on the KTP tasks: CLEAR-MOT of the tracks and
// of the raw detections against the rendered ground truth, in the paper's table layout.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.h"
#include "output_path.h"
#include "rhap/core/error.h"
#include "rhap/distance/grid_field.h"
#include "rhap/io/output_files.h"
#include "rhap/perception/segmenter.h"
#include "rhap/prediction/baselines.h"
#include "rhap/prediction/evaluate.h"
#include "rhap/prediction/gp_predictor.h"
#include "rhap/sim/perceived_walkers.h"
#include "rhap/sim/perception_eval.h"
#include "rhap/sim/rgbd_png.h"

namespace rhap::cli {
namespace {

struct PerceiveOptions {
  std::vector<std::string> scenarios;
  std::string backend = "truth";
  std::string camera = "robot";
  int detect_every = 1;
  bool head = false;
  double duration_s = 8.0;  // eval: seconds per sequence; 0 = the whole sequence (20 s)
  int seed = 1;
  bool json = false;
  std::string tracks_csv;
  // frame
  double time_s = 5.0;
  std::string out;
  bool labels = false;
  // predict
  std::string predict_camera = "static";
  double minutes = 1.0;
  int walkers = 2;
};

// The paper's Table (image processing): CenterMask2-Lite on KTP, and KTP's own tracker.
struct PaperRow {
  const char* task;
  double motp_ours, motp_ktp, mota_ours, mota_ktp, fp_ours, fp_ktp, fn_ours, fn_ktp;
};
const PaperRow kPaper[] = {
    {"back_and_forth", 0.176, 0.196, 91.7, 88.97, 5.9, 2.4, 1.1, 8.5},
    {"random_walk", 0.171, 0.171, 76.0, 70.93, 2.3, 9.8, 8.6, 18.9},
    {"side_by_side", 0.151, 0.146, 85.9, 87.22, 0.7, 1.2, 6.7, 11.6},
    {"running", 0.136, 0.143, 91.6, 94.57, 0.0, 1.1, 4.2, 4.4},
    {"group", 0.198, 0.181, 59.4, 47.91, 1.7, 9.1, 15.8, 42.53},
};

// Rough wall time of a rendered and perceived frame on this 2-core machine (measured: render
// ≈ 50 ms; segmentation ≈ 1 ms truth, ≈ 300 ms dnn or hog), for the cost printed up front.
double seconds_per_frame(const std::string& backend, int detect_every) {
  const double segment_s = backend == "truth" ? 0.002 : 0.3;
  return 0.05 + segment_s / std::max(1, detect_every);
}

std::string about(double seconds) {
  std::ostringstream os;
  if (seconds < 90)
    os << "about " << std::max(5, static_cast<int>(std::lround(seconds / 5) * 5)) << " s";
  else
    os << "about " << std::lround(seconds / 60) << " min";
  return os.str();
}

sim::SequenceCamera parse_camera(const std::string& c) {
  if (c == "robot") return sim::SequenceCamera::kRobot;
  if (c == "static") return sim::SequenceCamera::kStatic;
  throw Error("--camera: '" + c + "' is not one of robot, static");
}

sim::PerceptionEvalParams eval_params(const PerceiveOptions& o) {
  sim::PerceptionEvalParams p;
  p.perception.detect_every = o.detect_every;
  p.perception.localizer.head_mode = o.head;
  p.duration_s = o.duration_s;
  check(o.seed >= 0, "--seed", "must be ≥ 0");
  p.seed = static_cast<uint64_t>(o.seed);
  return p;
}

nlohmann::json mot_json(const perception::ClearMotResult& r) {
  return {{"frames", r.frames},
          {"ground_truth", r.ground_truth},
          {"matches", r.matches},
          {"motp_m", r.motp_m()},
          {"mota", r.mota()},
          {"fp_rate", r.fp_rate()},
          {"fn_rate", r.fn_rate()},
          {"false_positives", r.false_positives},
          {"false_negatives", r.false_negatives},
          {"id_switches", r.id_switches}};
}

int run_eval(const PerceiveOptions& o) {
  check_output_folder(o.tracks_csv, "--tracks-csv");
  std::vector<std::string> names = o.scenarios;
  if (names.empty() || (names.size() == 1 && names[0] == "all"))
    names = sim::perception_sequence_names();
  const sim::SequenceCamera camera = parse_camera(o.camera);
  const std::string& backend = o.backend;
  const sim::PerceptionEvalParams base = eval_params(o);
  {
    check(o.duration_s >= 0, "--duration", "must be ≥ 0 (0 = the whole sequence)");
    const double seq_s = o.duration_s > 0 ? o.duration_s : 20.0;
    const int frames = static_cast<int>(std::floor(seq_s * 15.0)) + 1;  // 15 Hz sequences
    const double cost =
        static_cast<double>(names.size()) * frames * seconds_per_frame(backend, o.detect_every);
    std::cerr << "rhap perceive eval: " << names.size() << " sequence(s) x " << frames
              << " frames, back-end " << backend << ", " << o.camera << " camera: " << about(cost)
              << " here";
    if (o.duration_s > 0 && o.duration_s < 20) std::cerr << "; --duration 20 for whole sequences";
    if (backend == "truth") std::cerr << "; --backend dnn for the detector (~0.35 s a frame)";
    if (cost > 90) std::cerr << "; the defaults (truth, --duration 8) take about 25 s";
    std::cerr << "\n";
  }
  std::vector<sim::PerceptionEvalResult> results;
  for (const std::string& name : names) {
    const sim::PerceptionSequence seq = sim::make_perception_sequence(name, camera, o.seed);
    sim::PerceptionEvalParams p = base;
    p.progress = [&](int k, int n) {
      if (k % 15 == 0 || k == n)
        std::cerr << "\rrhap perceive: " << name << " frame " << k << " / " << n << std::flush;
    };
    results.push_back(sim::evaluate_perception(seq, perception::make_segmenter(backend), p));
    std::cerr << "\n";
  }
  if (!o.tracks_csv.empty()) {
    io::write_file_atomically(o.tracks_csv, [&](const std::string& temp) {
      std::ofstream f(temp);
      check(f.good(), "--tracks-csv", "cannot write " + o.tracks_csv);
      f << "# perceived tracks: sequence, t_s, track id, x_m, y_m (map frame)\n"
           "sequence,t_s,id,x_m,y_m\n";
      for (const auto& r : results)
        for (const auto& p : r.perceived)
          f << r.sequence << "," << p.t_s << "," << p.track_id << "," << p.position_m.x() << ","
            << p.position_m.y() << "\n";
      f.close();
      check(f.good(), "--tracks-csv", "cannot write " + o.tracks_csv);
    });
  }
  if (o.json) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& r : results)
      rows.push_back({{"sequence", r.sequence},
                      {"backend", r.backend},
                      {"camera", r.camera},
                      {"detect_every", o.detect_every},
                      {"head_mode", o.head},
                      {"frames", r.frames},
                      {"segmented_frames", r.segmented_frames},
                      {"tracks", mot_json(r.tracks)},
                      {"detections", mot_json(r.detections)},
                      {"median_ms",
                       {{"render", r.render_ms},
                        {"segment", r.segment_ms},
                        {"localize", r.localize_ms},
                        {"track", r.track_ms}}}});
    std::cout << rows.dump(2) << "\n";
    return 0;
  }
  std::cout
      << "Person perception, back-end " << backend << ", " << o.camera << " camera, detector every "
      << o.detect_every << " frame(s)" << (o.head ? ", head positions" : "") << "\n"
      << "CLEAR-MOT of the tracks (and of the per-frame detections, as the paper scored):\n\n";
  std::cout << std::left << std::setw(16) << "task" << std::right << std::setw(8) << "frames"
            << std::setw(10) << "MOTP m" << std::setw(9) << "MOTA %" << std::setw(8) << "FP %"
            << std::setw(8) << "FN %" << std::setw(6) << "IDSW"
            << "  |" << std::setw(10) << "det MOTP" << std::setw(9) << "det MOTA"
            << "  |" << std::setw(12) << "paper MOTP" << std::setw(12) << "paper MOTA"
            << "\n";
  std::cout << std::fixed;
  for (const auto& r : results) {
    const PaperRow* paper = nullptr;
    for (const PaperRow& row : kPaper)
      if (r.sequence == row.task) paper = &row;
    std::cout << std::left << std::setw(16) << r.sequence << std::right << std::setw(8) << r.frames
              << std::setprecision(3) << std::setw(10) << r.tracks.motp_m() << std::setprecision(1)
              << std::setw(9) << 100 * r.tracks.mota() << std::setw(8) << 100 * r.tracks.fp_rate()
              << std::setw(8) << 100 * r.tracks.fn_rate() << std::setw(6) << r.tracks.id_switches
              << "  |" << std::setprecision(3) << std::setw(10) << r.detections.motp_m()
              << std::setprecision(1) << std::setw(9) << 100 * r.detections.mota() << "  |";
    if (paper)
      std::cout << std::setprecision(3) << std::setw(12) << paper->motp_ours << std::setprecision(1)
                << std::setw(12) << paper->mota_ours;
    std::cout << "\n";
  }
  std::cout << std::setprecision(2) << "\nmedian ms per frame: ";
  for (const auto& r : results)
    std::cout << r.sequence << " render " << r.render_ms << ", segment " << r.segment_ms
              << ", localize " << r.localize_ms << ", track " << r.track_ms << "; ";
  std::cout << "\npaper columns: CenterMask2-Lite on the KTP dataset (real images), for scale.\n";
  return 0;
}

int run_frame(const PerceiveOptions& o) {
  check(o.scenarios.size() == 1, "--scenario", "give exactly one sequence name");
  check(!o.out.empty(), "--out", "an output PNG path is required");
  const sim::PerceptionSequence seq =
      sim::make_perception_sequence(o.scenarios[0], parse_camera(o.camera), o.seed);
  check(o.time_s >= 0.0 && o.time_s <= seq.duration_s, "--time",
        "must lie in [0, " + format_number(seq.duration_s) + "] s");
  std::vector<sim::RenderPerson> bodies;
  for (const sim::PersonTruth& p : seq.people_at(o.time_s))
    bodies.push_back(sim::person_with_colours(p.id, p.position_m, p.heading_rad, p.speed_mps,
                                              2 * M_PI * p.speed_mps * o.time_s / 1.4));
  const perception::RgbdFrame frame =
      sim::render(sim::render_world_from_scene(seq.scene), bodies, seq.intrinsics,
                  seq.camera_pose(o.time_s), o.time_s, {}, static_cast<uint64_t>(o.seed));
  constexpr double kMinDepthM = 0.5, kMaxDepthM = 8.0;  // the depth half's colour range
  sim::write_rgbd_png(o.out, frame, kMinDepthM, kMaxDepthM, o.labels);
  if (!o.json) {
    std::cerr << "rhap perceive: wrote " << o.out << "\n";
    return 0;
  }
  // Truth pixels per person (label k + 1 = person k) and the depth returns.
  std::map<int, int64_t> pixels;
  for (uint16_t label : frame.truth_instances.data)
    if (label > 0) ++pixels[label - 1];
  nlohmann::json people = nlohmann::json::array();
  for (const sim::PersonTruth& p : seq.people_at(o.time_s))
    people.push_back({{"id", p.id},
                      {"x_m", p.position_m.x()},
                      {"y_m", p.position_m.y()},
                      {"heading_rad", p.heading_rad},
                      {"speed_mps", p.speed_mps},
                      {"pixels", pixels.count(p.id) ? pixels[p.id] : 0}});
  nlohmann::json j = {{"scenario", o.scenarios[0]},
                      {"camera", o.camera},
                      {"time_s", o.time_s},
                      {"seed", o.seed},
                      {"out", o.out},
                      {"width", frame.intrinsics.width},
                      {"height", frame.intrinsics.height},
                      {"depth_range_m", {kMinDepthM, kMaxDepthM}},
                      {"valid_depth_pixels", perception::valid_depth_pixels(frame.depth_m)},
                      {"people", people}};
  std::cout << j.dump(2) << "\n";
  return 0;
}

// The paper's prediction rows from RGB-D sources: ADE/FDE of CVM, LVM and the paper's predictor
// when fed the true positions ("motion capture") and the perceived ones of a static and a robot
// camera, always scored against the true futures.
int run_predict(const PerceiveOptions& o) {
  using namespace prediction;
  check(o.minutes > 0 && o.minutes <= 120, "--minutes", "must lie in (0, 120]");
  check(o.predict_camera == "static" || o.predict_camera == "robot" || o.predict_camera == "both",
        "--camera", "'" + o.predict_camera + "' is not one of static, robot, both");
  const std::string& backend = o.backend;
  std::vector<sim::SequenceCamera> cameras;
  if (o.predict_camera != "robot") cameras.push_back(sim::SequenceCamera::kStatic);
  if (o.predict_camera != "static") cameras.push_back(sim::SequenceCamera::kRobot);
  {
    const int frames = static_cast<int>(std::floor(60.0 * o.minutes * 10.0)) + 1;  // 10 Hz
    const double cost =
        static_cast<double>(cameras.size()) * frames * seconds_per_frame(backend, o.detect_every) +
        5.0;  // the predictors' evaluation
    std::cerr << "rhap perceive predict: " << o.predict_camera << " camera"
              << (cameras.size() > 1 ? "s" : "") << ", " << o.minutes << " min (" << frames
              << " frames" << (cameras.size() > 1 ? " each" : "") << "), back-end " << backend
              << ": " << about(cost) << " here";
    if (o.predict_camera != "both") std::cerr << "; --camera both for the robot camera too";
    if (backend == "truth") std::cerr << "; --backend dnn for the detector (~0.35 s a frame)";
    if (cost > 90) std::cerr << "; the defaults (static, 1 min, truth) take about 30 s";
    std::cerr << "\n";
  }
  CvmPredictor cvm(SingleSample::kStationary);
  LvmPredictor lvm(SingleSample::kStationary);
  GpPredictor gp(GpPredictorParams::paper_oxford_ihm());
  const std::vector<const Predictor*> predictors = {&cvm, &lvm, &gp};
  ProtocolParams protocol = ProtocolParams::atlas();
  protocol.completeness = Completeness::kAgent;
  protocol.resampling = Resampling::kLinear;  // 10 Hz frames onto the 0.4 s grid
  protocol.grid_origin_s = 0.0;               // one grid for truth and perception
  EvaluationParams params;
  struct Row {
    std::string source;
    EvaluationTable table;
    double error_m = 0.0;
    int64_t samples = 0, truth_samples = 0;
  };
  std::vector<Row> rows;
  for (size_t c = 0; c < cameras.size(); ++c) {
    sim::PerceivedWalkersParams wp;
    wp.duration_s = 60.0 * o.minutes;
    wp.walkers = o.walkers;
    wp.camera = cameras[c];
    wp.backend = backend;
    wp.detect_every = o.detect_every;
    wp.seed = static_cast<uint64_t>(o.seed);
    const char* name = cameras[c] == sim::SequenceCamera::kStatic ? "static" : "robot";
    wp.progress = [name](int k, int n) {
      if (k % 100 == 0 || k == n)
        std::cerr << "\rrhap perceive predict: " << name << " camera frame " << k << " / " << n
                  << std::flush;
    };
    const sim::PerceivedWalkers w = sim::record_perceived_walkers(wp);
    std::cerr << "\n";
    params.context.goals_m = w.goals_m;
    params.context.obstacles =
        std::make_shared<distance::GridDistanceField2>(w.floor_sdf_m, distance::Outside::kFree);
    if (c == 0)
      rows.push_back({"motion capture", evaluate(w.truth, protocol, predictors, params), 0.0,
                      w.truth_samples, w.truth_samples});
    // Observations from the perceived tracks, futures from the truth at the same times.
    std::vector<PredictionProblem> problems = extract_problems(w.perceived, protocol);
    const int steps = protocol.longest_horizon_steps();
    std::vector<PredictionProblem> kept;
    for (PredictionProblem& p : problems) {
      bool any = false;
      for (size_t i = 0; i < p.scene.people.size(); ++i) {
        if (p.futures_m[i].empty()) continue;
        const TrackRecord& truth = w.truth.tracks[p.scene.people[i].id - 1];
        std::vector<Vec2> future;
        Vec2 q;
        for (int k = 1; k <= steps; ++k)
          if (sim::truth_at(truth, p.scene.t_now_s + k * p.scene.dt_s, 0.2, &q))
            future.push_back(q);
        p.futures_m[i] = future.size() == static_cast<size_t>(steps) ? future : std::vector<Vec2>{};
        any |= !p.futures_m[i].empty();
      }
      apply_context(p.scene, params.context);
      if (any) kept.push_back(std::move(p));
    }
    EvaluationTable t = evaluate_problems(kept, protocol.step_s, predictors, params);
    rows.push_back({std::string(name) + " RGB-D (" + backend + ")", std::move(t), w.mean_error_m,
                    w.perceived_samples, w.truth_samples});
  }
  if (o.json) {
    nlohmann::json j = nlohmann::json::array();
    for (const Row& r : rows) {
      nlohmann::json cells = nlohmann::json::array();
      for (const MethodResult& m : r.table.methods)
        for (const EvaluationCell& c : m.cells)
          cells.push_back({{"method", m.method},
                           {"horizon_s", c.horizon_s},
                           {"problems", c.problems()},
                           {"ade_m", c.agent_ade_m.mean()},
                           {"fde_m", c.agent_fde_m.mean()}});
      j.push_back({{"source", r.source},
                   {"backend", backend},
                   {"minutes", o.minutes},
                   {"walkers", o.walkers},
                   {"position_error_m", r.error_m},
                   {"perceived_samples", r.samples},
                   {"truth_samples", r.truth_samples},
                   {"cells", cells}});
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "Prediction from perceived positions (" << o.minutes << " min, " << o.walkers
            << " walkers, Oxford-IHM-like arena), scored against the true futures; per-agent "
               "ADE / FDE in m\n\n";
  std::cout << std::left << std::setw(26) << "source" << std::setw(8) << "method";
  for (const EvaluationCell& c : rows[0].table.methods[0].cells)
    std::cout << std::right << std::setw(15) << (format_number(c.horizon_s) + " s");
  std::cout << std::setw(10) << "problems" << std::setw(12) << "pos err m"
            << "\n"
            << std::fixed << std::setprecision(3);
  for (const Row& r : rows)
    for (const MethodResult& m : r.table.methods) {
      std::cout << std::left << std::setw(26) << r.source << std::setw(8) << m.method << std::right;
      for (const EvaluationCell& c : m.cells)
        std::cout << std::setw(8) << c.agent_ade_m.mean() << " /" << std::setw(5)
                  << std::setprecision(2) << c.agent_fde_m.mean() << std::setprecision(3);
      std::cout << std::setw(10) << m.cells.back().problems() << std::setw(12) << r.error_m << "\n";
    }
  return 0;
}

}  // namespace

Command add_perceive(CLI::App& root) {
  CLI::App* app = root.add_subcommand("perceive", "Person perception on rendered RGB-D frames");
  app->require_subcommand(1);
  auto o = std::make_shared<PerceiveOptions>();
  CLI::App* eval = app->add_subcommand("eval", "CLEAR-MOT on the KTP-like rendered sequences");
  eval->add_option("--scenario", o->scenarios,
                   "back_and_forth, random_walk, side_by_side, running, group or all (default)");
  eval->add_option("--backend", o->backend,
                   "truth (rendered labels), dnn (CenterNet + selfie, needs the models) or hog")
      ->capture_default_str();
  eval->add_option("--camera", o->camera, "robot (HSR head camera, moving) or static");
  eval->add_option("--detect-every", o->detect_every,
                   "run the segmenter on every N-th frame, track in between");
  eval->add_flag("--head", o->head, "head positions (top 10 % of the mask + 12.5 cm)");
  eval->add_option("--duration", o->duration_s,
                   "seconds per sequence; 20 or 0 = the whole sequence (the published tables)")
      ->capture_default_str();
  eval->add_option("--seed", o->seed, "random walks and render noise");
  eval->add_option("--tracks-csv", o->tracks_csv, "write the perceived tracks");
  eval->add_flag("--json", o->json, "print JSON");
  CLI::App* frame = app->add_subcommand("frame", "Render one frame (RGB | depth) to a PNG");
  frame->add_option("--scenario", o->scenarios, "sequence name")->required();
  frame->add_option("--time", o->time_s, "seconds into the sequence");
  frame->add_option("--camera", o->camera, "robot or static");
  frame->add_option("--seed", o->seed, "random walks and render noise");
  frame->add_option("--out", o->out, "output PNG")->required();
  frame->add_flag("--labels", o->labels, "tint each person's truth pixels");
  frame->add_flag("--json", o->json, "print the frame's size, depth returns and people as JSON");
  CLI::App* predict = app->add_subcommand(
      "predict", "ADE/FDE of predictors fed perceived positions (static / robot camera)");
  predict->add_option("--camera", o->predict_camera, "static, robot or both")
      ->capture_default_str();
  predict->add_option("--minutes", o->minutes, "simulated minutes per camera")
      ->capture_default_str();
  predict->add_option("--walkers", o->walkers, "people in the arena")->capture_default_str();
  predict
      ->add_option("--backend", o->backend,
                   "truth (rendered labels), dnn (CenterNet + selfie, needs the models) or hog")
      ->capture_default_str();
  predict->add_option("--detect-every", o->detect_every, "segment every N-th frame");
  predict->add_option("--seed", o->seed, "walkers and render noise");
  predict->add_flag("--json", o->json, "print JSON");
  return {app, [o, eval, predict]() {
            if (eval->parsed()) return run_eval(*o);
            if (predict->parsed()) return run_predict(*o);
            return run_frame(*o);
          }};
}

}  // namespace rhap::cli
