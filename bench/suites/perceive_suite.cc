#include "suites/perceive_suite.h"

#include <algorithm>
#include <iomanip>
#include <map>
#include <memory>
#include <sstream>
#include <tuple>

#include "rhap/core/error.h"
#include "rhap/core/parallel.h"
#include "rhap/core/timer.h"
#include "rhap/io/scene.h"
#include "rhap/perception/dnn_segmenter.h"
#include "rhap/perception/person_perception.h"
#include "rhap/perception/static_map.h"
#include "rhap/sim/perception_eval.h"
#include "rhap/sim/perception_sequences.h"
#include "rhap/sim/person_body.h"
#include "rhap/sim/render_world.h"
#include "rhap/sim/rgbd_renderer.h"

namespace rhap::bench {
namespace {

const std::vector<std::string> kBackends = {"truth", "hog", "dnn"};

StageTime stage_of(const std::vector<double>& ms) {
  StageTime s;
  s.frames = static_cast<int>(ms.size());
  if (ms.empty()) return s;
  s.median_ms = median(ms);
  s.p90_ms = quantile(ms, 0.9);
  return s;
}

double mean_of(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}

// The static map of the closed loop (sim/episode.cc): the room's geometry, seeded with the room.
perception::StaticMapParams room_map_params(const grid::OccupancyGrid3& room, bool incremental) {
  perception::StaticMapParams p;
  p.geometry = room.geometry();
  p.cloud.floor_height_m = 0.12;  // floor returns reach ±5 cm at 4 m (2σ of the depth noise)
  p.incremental = incremental;
  return p;
}

// Frames of `seq` from t = 0 at its frame rate, people with colours and gait phases.
std::vector<perception::RgbdFrame> render_frames(const sim::PerceptionSequence& seq, int count,
                                                 std::vector<double>* render_ms) {
  const sim::RenderWorld world = sim::render_world_from_scene(seq.scene);
  const sim::RenderParams rp;
  std::map<int, double> phase;
  double last_t = 0.0;
  std::vector<perception::RgbdFrame> frames;
  for (int k = 0; k < count; ++k) {
    const double t = k / seq.frame_hz;
    std::vector<sim::RenderPerson> bodies;
    for (const sim::PersonTruth& p : seq.people_at(t)) {
      double& ph = phase[p.id];
      ph = sim::advance_gait_phase(ph, p.speed_mps, t - last_t, rp.body.stride_length_m);
      bodies.push_back(
          sim::person_with_colours(p.id, p.position_m, p.heading_rad, p.speed_mps, ph));
    }
    last_t = t;
    Stopwatch sw;
    frames.push_back(sim::render(world, bodies, seq.intrinsics, seq.camera_pose(t), t, rp,
                                 1000003ull + static_cast<uint64_t>(k)));
    render_ms->push_back(sw.elapsed_ms());
  }
  return frames;
}

std::string fmt(double v, int precision = 2) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(precision) << v;
  return os.str();
}

// A right-aligned table cell `width` wide with at least two spaces before it, however long the
// text: columns never run together.
std::string col(const std::string& text, int width) {
  const int pad = std::max(2, width - static_cast<int>(text.size()));
  return std::string(static_cast<size_t>(pad), ' ') + text;
}

std::string fmt_stage(const StageTime& s) { return fmt(s.median_ms) + " (" + fmt(s.p90_ms) + ")"; }

nlohmann::json stage_json(const StageTime& s) {
  return {{"median_ms", s.median_ms}, {"p90_ms", s.p90_ms}, {"frames", s.frames}};
}

}  // namespace

void PerceiveBenchOptions::validate() const {
  const std::string where = "bench perceive";
  check(!backends.empty(), where, "--backends: give at least one of truth, hog, dnn");
  for (size_t i = 0; i < backends.size(); ++i) {
    const std::string& b = backends[i];
    check(std::find(kBackends.begin(), kBackends.end(), b) != kBackends.end(), where,
          "--backends: unknown back-end '" + b + "' (allowed: truth, hog, dnn, comma-separated)");
    check(std::find(backends.begin(), backends.begin() + i, b) == backends.begin() + i, where,
          "--backends: '" + b + "' is given twice");
  }
  check(frames >= 1, where, "--frames = " + std::to_string(frames) + " must be ≥ 1");
  check(warmup_frames >= 0, where, "warmup frames must be ≥ 0");
  check(!detect_every.empty(), where, "give at least one detect-every N");
  for (int n : detect_every)
    check(n >= 1, where, "--detect-every N = " + std::to_string(n) + " must be ≥ 1");
  check_non_negative(mota_seconds, where, "--mota-seconds");
  check(threads >= 0, where, "--threads must be ≥ 0");
}

PerceiveBenchReport run_perceive_bench(const PerceiveBenchOptions& o) {
  o.validate();
  const auto progress = [&](const std::string& what) {
    if (o.progress) o.progress(what);
  };
  PerceiveBenchReport report;
  const int threads = o.threads > 0 ? o.threads : num_threads();
  ScopedThreads scoped(threads);
  report.threads = threads;
  report.sequence = o.sequence;
  report.mota_seconds = o.mota_seconds;
  const sim::PerceptionSequence seq = sim::make_perception_sequence(o.sequence);
  report.width = seq.intrinsics.width;
  report.height = seq.intrinsics.height;
  const int total = o.warmup_frames + o.frames;
  const auto measured = [&](int k) { return k >= o.warmup_frames; };

  // Render.
  progress("render " + std::to_string(total) + " frames of " + o.sequence);
  std::vector<double> render_ms;
  const std::vector<perception::RgbdFrame> frames = render_frames(seq, total, &render_ms);
  report.render = stage_of({render_ms.begin() + o.warmup_frames, render_ms.end()});

  // Segmentation, localisation, removal and tracking per back-end.
  perception::SegmenterOptions so;
  so.model_dir = o.model_dir;
  std::vector<std::string> available;
  for (const std::string& name : o.backends) {
    SegmenterRow row;
    row.backend = name;
    std::unique_ptr<perception::Segmenter> seg;
    try {
      seg = perception::make_segmenter(name, so);
    } catch (const Error& e) {
      row.available = false;
      row.skipped_reason = e.what();
      progress("segment " + name + ": skipped (" + row.skipped_reason + ")");
      report.segmenters.push_back(row);
      continue;
    }
    progress("segment " + name);
    available.push_back(name);
    perception::PersonPerception pp(std::move(seg));
    const auto* dnn = dynamic_cast<const perception::DnnSegmenter*>(&pp.segmenter());
    std::vector<double> seg_ms, loc_ms, rem_ms, trk_ms, people, det_ms, selfie_ms, mask_ms;
    for (int k = 0; k < total; ++k) {
      const perception::PerceptionStep step = pp.process(frames[k], true);
      if (!measured(k)) continue;
      seg_ms.push_back(step.timings.ms("segment"));
      loc_ms.push_back(step.timings.ms("localize"));
      rem_ms.push_back(step.timings.ms("remove"));
      trk_ms.push_back(step.timings.ms("track"));
      people.push_back(static_cast<double>(step.detections.size()));
      if (dnn) {
        det_ms.push_back(dnn->last_timings().ms("detector"));
        selfie_ms.push_back(dnn->last_timings().ms("selfie"));
        mask_ms.push_back(dnn->last_timings().ms("mask"));
      }
    }
    row.segment = stage_of(seg_ms);
    row.localize = stage_of(loc_ms);
    row.remove = stage_of(rem_ms);
    row.track = stage_of(trk_ms);
    row.people_per_frame = median(people);
    if (dnn) {
      row.dnn_detector = stage_of(det_ms);
      row.dnn_selfie = stage_of(selfie_ms);
      row.dnn_mask = stage_of(mask_ms);
    }
    report.segmenters.push_back(row);
  }
  double truth_ms = 0.0;
  for (const SegmenterRow& r : report.segmenters)
    if (r.backend == "truth" && r.available) truth_ms = r.segment.median_ms;
  for (SegmenterRow& r : report.segmenters)
    if (r.available && truth_ms > 0.0) r.segment_vs_truth = r.segment.median_ms / truth_ms;

  // Static map on the rendered frames, people removed with the truth masks (the same depth for
  // both maps, so only the maintenance differs).
  progress("static map: incremental vs full on the rendered frames");
  const grid::OccupancyGrid3 room = io::rasterise3(seq.scene);
  {
    perception::StaticMap inc(room_map_params(room, true)), full(room_map_params(room, false));
    inc.seed(room);
    full.seed(room);
    const auto truth = perception::make_segmenter("truth");
    std::vector<perception::StaticMapUpdateReport> ri, rf;
    for (int k = 0; k < total; ++k) {
      const perception::DepthImage depth =
          perception::remove_people(frames[k], truth->segment(frames[k]));
      const auto a = inc.integrate(frames[k], depth);
      const auto b = full.integrate(frames[k], depth);
      if (measured(k)) {
        ri.push_back(a);
        rf.push_back(b);
      }
    }
    std::tie(report.map_incremental, report.map_full) =
        map_bench_rows("rendered room", ri, rf, static_cast<double>(room.geometry().count()));
  }
  if (o.map_suite) {
    MapBenchOptions mo;
    mo.frames = o.frames;
    mo.warmup_frames = std::min(o.warmup_frames, 5);
    mo.threads = threads;
    mo.progress = [&](const std::string& w) { progress("map suite: " + w); };
    report.map_suite = run_map_bench(mo);
  }

  // The whole cycle: dnn, else the best available of the requested back-ends.
  for (const char* b : {"dnn", "hog", "truth"})
    if (std::find(available.begin(), available.end(), b) != available.end()) {
      report.cycle_backend = b;
      break;
    }
  if (report.cycle_backend != "dnn") {
    const bool asked = std::find(o.backends.begin(), o.backends.end(), "dnn") != o.backends.end();
    report.cycle_backend_note =
        asked ? "dnn was skipped (its models are missing); the cycle runs " + report.cycle_backend
              : "dnn was not requested (--backends); the cycle runs " + report.cycle_backend;
  }
  if (report.cycle_backend.empty()) return report;  // nothing available (truth always is)
  // Every N runs on the same frame before the next frame, so that load from other processes on
  // a shared machine falls on all of them alike (same-run ratios).
  progress("cycle " + report.cycle_backend + ", segmenter every N frames, N interleaved per frame");
  struct CycleRun {
    std::unique_ptr<perception::PersonPerception> perception;
    std::unique_ptr<perception::StaticMap> map;
    std::vector<double> frame_ms, seg_ms, loc_ms, rem_ms, trk_ms, map_ms;
  };
  std::vector<CycleRun> runs;
  for (int n : o.detect_every) {
    perception::PersonPerceptionParams pp_params;
    pp_params.detect_every = n;
    CycleRun run;
    run.perception = std::make_unique<perception::PersonPerception>(
        perception::make_segmenter(report.cycle_backend, so), pp_params);
    run.map = std::make_unique<perception::StaticMap>(room_map_params(room, true));
    run.map->seed(room);
    runs.push_back(std::move(run));
  }
  for (int k = 0; k < total; ++k) {
    for (CycleRun& run : runs) {
      Stopwatch sw;
      const perception::PerceptionStep step = run.perception->process(frames[k], true);
      double m_ms = 0.0;
      if (step.static_depth)
        m_ms = run.map->integrate(frames[k], *step.static_depth).timings.total_ms();
      const double ms = sw.elapsed_ms();
      if (!measured(k)) continue;
      run.frame_ms.push_back(ms);
      run.trk_ms.push_back(step.timings.ms("track"));
      if (step.segmented) {
        run.seg_ms.push_back(step.timings.ms("segment"));
        run.loc_ms.push_back(step.timings.ms("localize"));
        run.rem_ms.push_back(step.timings.ms("remove"));
        run.map_ms.push_back(m_ms);
      }
    }
  }
  for (size_t i = 0; i < runs.size(); ++i) {
    const int n = o.detect_every[i];
    const CycleRun& run = runs[i];
    CycleRow row;
    row.detect_every = n;
    row.frame = stage_of(run.frame_ms);
    row.mean_ms = mean_of(run.frame_ms);
    row.hz = row.mean_ms > 0.0 ? 1000.0 / row.mean_ms : 0.0;
    row.segment = stage_of(run.seg_ms);
    row.localize = stage_of(run.loc_ms);
    row.remove = stage_of(run.rem_ms);
    row.track = stage_of(run.trk_ms);
    row.map = stage_of(run.map_ms);

    // What N costs: CLEAR-MOT of the tracks on the rendered sequences.
    perception::ClearMotResult pooled;
    for (const std::string& name : o.mota_sequences) {
      const sim::PerceptionSequence ms = sim::make_perception_sequence(name);
      sim::PerceptionEvalParams ep;
      ep.perception.detect_every = n;
      ep.duration_s = o.mota_seconds;
      const std::string what = "mota " + name + " N = " + std::to_string(n);
      progress(what);
      const sim::PerceptionEvalResult r =
          sim::evaluate_perception(ms, perception::make_segmenter(report.cycle_backend, so), ep);
      row.mota_by_sequence.push_back({name, {r.tracks.mota(), r.tracks.motp_m()}});
      pooled.frames += r.tracks.frames;
      pooled.ground_truth += r.tracks.ground_truth;
      pooled.matches += r.tracks.matches;
      pooled.false_positives += r.tracks.false_positives;
      pooled.false_negatives += r.tracks.false_negatives;
      pooled.id_switches += r.tracks.id_switches;
      pooled.distance_sum_m += r.tracks.distance_sum_m;
    }
    row.mota = pooled.mota();
    row.motp_m = pooled.motp_m();
    report.cycle.push_back(row);
  }
  if (report.cycle_backend == "dnn") {
    int best = 0;
    for (const CycleRow& r : report.cycle)
      if (r.hz >= report.target_hz && (best == 0 || r.detect_every < best)) best = r.detect_every;
    report.target_met_at = best;
  }
  return report;
}

std::string format_table(const PerceiveBenchReport& r) {
  std::ostringstream os;
  os << "perception per frame: " << r.width << "x" << r.height << ", sequence " << r.sequence
     << " (robot head camera), " << r.render.frames << " measured frames, " << r.threads
     << " thread(s); medians (p90) in ms\n\n";
  os << "render (not part of perception): " << fmt_stage(r.render) << "\n\n";
  os << "segmentation back-ends (PersonPerception, every frame)\n";
  os << std::left << std::setw(8) << "backend" << col("segment", 20) << col("vs truth", 10)
     << col("localize", 18) << col("remove", 18) << col("track", 18) << col("people", 8) << "\n";
  for (const SegmenterRow& s : r.segmenters) {
    if (!s.available) {
      os << std::left << std::setw(8) << s.backend << "skipped: " << s.skipped_reason << "\n";
      continue;
    }
    os << std::left << std::setw(8) << s.backend << col(fmt_stage(s.segment), 20)
       << col(s.segment_vs_truth > 0 ? fmt(s.segment_vs_truth, 1) + "x" : "-", 10)
       << col(fmt_stage(s.localize), 18) << col(fmt_stage(s.remove), 18)
       << col(fmt_stage(s.track), 18) << col(fmt(s.people_per_frame, 0), 8) << "\n";
    if (s.dnn_detector)
      os << "  dnn split: detector " << fmt_stage(*s.dnn_detector) << ", selfie "
         << fmt_stage(*s.dnn_selfie) << ", masks " << fmt_stage(*s.dnn_mask) << "\n";
  }
  os << "\nstatic map on the rendered frames (truth masks removed), same frames, same run\n";
  MapBenchReport rendered;
  rendered.threads = r.threads;
  rendered.rows = {r.map_incremental, r.map_full};
  os << format_table(rendered);
  os << "sdf = 3-D EDT update, floor = collapse + 2-D EDT update\n";
  if (r.map_suite)
    os << "\nbox-scene map suite (map_suite.h), same run\n" << format_table(*r.map_suite);
  os << "\nwhole cycle (segment + localize + remove + track + map) with " << r.cycle_backend;
  if (!r.cycle_backend_note.empty()) os << " (" << r.cycle_backend_note << ")";
  os << "; MOTA/MOTP of the tracks over " << (r.mota_seconds > 0 ? fmt(r.mota_seconds, 1) : "all")
     << " s of each sequence\n";
  os << std::right << std::setw(3) << "N" << col("mean", 9) << col("frame", 19) << col("Hz", 8)
     << col("segment", 19) << col("map", 18) << col("MOTA", 8) << col("MOTP m", 9);
  if (!r.cycle.empty())
    for (const auto& [name, v] : r.cycle.front().mota_by_sequence)
      os << col("MOTA " + name, static_cast<int>(name.size()) + 9);
  os << "\n";
  const double hz1 = r.cycle.empty() ? 0.0 : r.cycle.front().hz;
  const double mota1 = r.cycle.empty() ? 0.0 : r.cycle.front().mota;
  for (const CycleRow& c : r.cycle) {
    os << std::setw(3) << c.detect_every << col(fmt(c.mean_ms), 9) << col(fmt_stage(c.frame), 19)
       << col(fmt(c.hz, 1), 8) << col(fmt_stage(c.segment), 19) << col(fmt_stage(c.map), 18)
       << col(fmt(c.mota, 3), 8) << col(fmt(c.motp_m, 3), 9);
    for (const auto& [name, v] : c.mota_by_sequence)
      os << col(fmt(v.first, 3), static_cast<int>(name.size()) + 9);
    os << "   (Hz x" << fmt(c.hz / hz1, 2) << ", MOTA " << std::showpos << fmt(c.mota - mota1, 3)
       << std::noshowpos << " vs N = " << r.cycle.front().detect_every << ")\n";
  }
  os << "Hz = 1000 / mean per-frame ms (frames without the segmenter are cheap); segment and map "
        "on segmented frames\n";
  os << "target: whole cycle >= " << fmt(r.target_hz, 0) << " Hz with dnn: ";
  if (r.cycle_backend != "dnn") {
    os << "not measured (no dnn)\n";
  } else if (r.target_met_at > 0) {
    os << "met at N = " << r.target_met_at << "\n";
  } else {
    os << "not met at any N measured\n";
  }
  return os.str();
}

nlohmann::json to_json(const PerceiveBenchReport& r) {
  nlohmann::json j;
  j["threads"] = r.threads;
  j["width"] = r.width;
  j["height"] = r.height;
  j["sequence"] = r.sequence;
  j["frames"] = r.render.frames;
  j["render"] = stage_json(r.render);
  j["segmentation"] = nlohmann::json::array();
  for (const SegmenterRow& s : r.segmenters) {
    nlohmann::json e = {{"backend", s.backend}, {"available", s.available}};
    if (!s.available) {
      e["skipped_reason"] = s.skipped_reason;
    } else {
      e["segment"] = stage_json(s.segment);
      e["localize"] = stage_json(s.localize);
      e["remove"] = stage_json(s.remove);
      e["track"] = stage_json(s.track);
      e["people_per_frame"] = s.people_per_frame;
      e["segment_vs_truth"] = s.segment_vs_truth;
      if (s.dnn_detector)
        e["dnn_split"] = {{"detector", stage_json(*s.dnn_detector)},
                          {"selfie", stage_json(*s.dnn_selfie)},
                          {"mask", stage_json(*s.dnn_mask)}};
    }
    j["segmentation"].push_back(e);
  }
  MapBenchReport rendered;
  rendered.threads = r.threads;
  rendered.rows = {r.map_incremental, r.map_full};
  j["map"] = to_json(rendered);
  j["map"]["incremental_speedup"] = r.map_incremental.speedup;
  if (r.map_suite) j["map_suite"] = to_json(*r.map_suite);
  j["cycle"] = {{"backend", r.cycle_backend},
                {"note", r.cycle_backend_note},
                {"mota_seconds", r.mota_seconds},
                {"rows", nlohmann::json::array()}};
  for (const CycleRow& c : r.cycle) {
    nlohmann::json by = nlohmann::json::object();
    for (const auto& [name, v] : c.mota_by_sequence)
      by[name] = {{"mota", v.first}, {"motp_m", v.second}};
    j["cycle"]["rows"].push_back({{"detect_every", c.detect_every},
                                  {"frame", stage_json(c.frame)},
                                  {"mean_ms", c.mean_ms},
                                  {"hz", c.hz},
                                  {"segment", stage_json(c.segment)},
                                  {"localize", stage_json(c.localize)},
                                  {"remove", stage_json(c.remove)},
                                  {"track", stage_json(c.track)},
                                  {"map", stage_json(c.map)},
                                  {"mota", c.mota},
                                  {"motp_m", c.motp_m},
                                  {"mota_by_sequence", by}});
  }
  j["target"] = {{"hz", r.target_hz},
                 {"backend", r.cycle_backend},
                 {"met", r.target_met_at > 0},
                 {"detect_every", r.target_met_at}};
  return j;
}

}  // namespace rhap::bench
