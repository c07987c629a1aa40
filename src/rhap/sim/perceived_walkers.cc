#include "rhap/sim/perceived_walkers.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

#include "rhap/core/error.h"
#include "rhap/distance/edt.h"
#include "rhap/perception/assignment.h"
#include "rhap/perception/person_perception.h"
#include "rhap/sim/arena.h"
#include "rhap/sim/person_body.h"
#include "rhap/sim/walkers.h"

namespace rhap::sim {

void PerceivedWalkersParams::validate() const {
  const std::string where = "perceived walkers params";
  check_positive(duration_s, where, "duration_s");
  check(walkers >= 1, where, "walkers must be ≥ 1");
  check_positive(camera_hz, where, "camera_hz");
  check(detect_every >= 1, where, "detect_every must be ≥ 1");
  check_positive(association_radius_m, where, "association_radius_m");
}

bool truth_at(const prediction::TrackRecord& tr, double t, double max_gap_s, Vec2* p) {
  const auto& ts = tr.times_s;
  if (ts.empty() || t < ts.front() - 1e-9 || t > ts.back() + 1e-9) return false;
  const size_t j = std::lower_bound(ts.begin(), ts.end(), t - 1e-9) - ts.begin();
  if (j < ts.size() && std::abs(ts[j] - t) <= 1e-9) {
    *p = tr.positions_m[j];
    return true;
  }
  if (j == 0 || j >= ts.size() || ts[j] - ts[j - 1] > max_gap_s) return false;
  const double a = (t - ts[j - 1]) / (ts[j] - ts[j - 1]);
  *p = (1 - a) * tr.positions_m[j - 1] + a * tr.positions_m[j];
  return true;
}

PerceivedWalkers record_perceived_walkers(const PerceivedWalkersParams& params) {
  params.validate();
  PerceivedWalkers out;
  const io::Scene arena = oxford_ihm_arena();
  out.goals_m = oxford_ihm_goals();
  out.floor_sdf_m = distance::signed_distance(io::rasterise2(arena));
  const RenderWorld world = render_world_from_scene(arena);
  WalkerWorld walkers(out.floor_sdf_m, out.goals_m, WalkerParams{}, params.seed);
  std::mt19937_64 rng(params.seed ^ 0x5bd1e995ULL);
  std::uniform_int_distribution<int> goal(0, static_cast<int>(out.goals_m.size()) - 1);
  std::uniform_real_distribution<double> delay(0.0, 5.0);
  for (int k = 0; k < params.walkers; ++k) {
    WalkerSpec spec;
    spec.id = k + 1;
    spec.start_m = out.goals_m[goal(rng)];
    spec.start_delay_s = delay(rng);
    walkers.add(spec);
    out.truth.tracks.push_back({spec.id, {}, {}});
  }
  out.truth.name = "walkers (truth)";
  out.perceived.name = std::string("walkers (") +
                       (params.camera == SequenceCamera::kStatic ? "static" : "robot") +
                       " RGB-D, " + params.backend + ")";
  perception::PersonPerceptionParams pp;
  pp.detect_every = params.detect_every;
  perception::PersonPerception perception(perception::make_segmenter(params.backend), pp);
  const perception::PinholeIntrinsics K = params.camera == SequenceCamera::kStatic
                                              ? perception::realsense_640x480()
                                              : perception::xtion_640x480();
  const perception::Isometry3 static_pose =
      perception::camera_pose_look_at(Vec3(-2.5, -3.15, 2.0), Vec3(0.0, 1.0, 0.8));
  VecX q = VecX::Zero(8);
  q[0] = -2.2;  // in a corner walkers do not pass (they do not see this robot)
  q[1] = -2.8;
  q[2] = M_PI / 2;
  q[6] = -1.57;
  PeopleAnimator animator;
  // Per frame: (track id, walker index) matches and the perceived position.
  struct Match {
    double t;
    int track, walker;
    Vec2 p;
  };
  std::vector<Match> matches;
  std::map<int, std::map<int, int>> votes;  // track → walker → frames matched
  std::set<int> seen_tracks;
  const double dt = 1.0 / params.camera_hz;
  out.frames = static_cast<int>(std::floor(params.duration_s * params.camera_hz)) + 1;
  for (int f = 0; f < out.frames; ++f) {
    const double t = f * dt;
    if (f > 0) walkers.step(t - walkers.time_s());
    std::vector<int> present;
    for (size_t k = 0; k < walkers.walkers().size(); ++k)
      if (walkers.walkers()[k].present()) {
        present.push_back(static_cast<int>(k));
        out.truth.tracks[k].times_s.push_back(t);
        out.truth.tracks[k].positions_m.push_back(walkers.walkers()[k].position_m);
      }
    // The robot turns its base towards the nearest person (0.6 rad/s at most).
    if (params.camera == SequenceCamera::kRobot && !present.empty()) {
      Vec2 nearest = walkers.walkers()[present[0]].position_m;
      for (int k : present)
        if ((walkers.walkers()[k].position_m - q.head<2>()).norm() < (nearest - q.head<2>()).norm())
          nearest = walkers.walkers()[k].position_m;
      const Vec2 d = nearest - q.head<2>();
      const double want = std::atan2(d.y(), d.x());
      const double err = std::remainder(want - q[2], 2 * M_PI);
      q[2] += std::clamp(err, -0.6 * dt, 0.6 * dt);
    }
    const perception::Isometry3 pose = params.camera == SequenceCamera::kStatic
                                           ? static_pose
                                           : perception::hsr_head_camera_pose(q);
    const std::vector<RenderPerson> bodies = animator.update(walkers.walkers(), t);
    const perception::RgbdFrame frame = render(world, bodies, K, pose, t, params.render,
                                               params.seed * 1000003ull + static_cast<uint64_t>(f));
    const perception::PerceptionStep step = perception.process(frame);
    // Match reported tracks to present people.
    MatX cost(step.tracks.size(), present.size());
    for (size_t a = 0; a < step.tracks.size(); ++a) {
      seen_tracks.insert(step.tracks[a].id);
      for (size_t b = 0; b < present.size(); ++b)
        cost(a, b) = (step.tracks[a].position_m - walkers.walkers()[present[b]].position_m).norm();
    }
    const std::vector<int> m = perception::assign_min_cost(cost, params.association_radius_m);
    for (size_t a = 0; a < step.tracks.size(); ++a) {
      if (m[a] < 0) continue;
      const int w = present[m[a]];
      matches.push_back({t, step.tracks[a].id, w, step.tracks[a].position_m});
      ++votes[step.tracks[a].id][w];
    }
    if (params.progress) params.progress(f + 1, out.frames);
  }
  // Relabel: each track takes its majority person.
  std::map<int, int> label;
  for (const auto& [track, v] : votes)
    label[track] = std::max_element(v.begin(), v.end(), [](const auto& a, const auto& b) {
                     return a.second < b.second;
                   })->first;
  out.tracks_started = static_cast<int>(seen_tracks.size());
  out.tracks_dropped = static_cast<int>(seen_tracks.size() - label.size());
  for (size_t k = 0; k < walkers.walkers().size(); ++k)
    out.perceived.tracks.push_back({static_cast<int>(k) + 1, {}, {}});
  double err = 0.0;
  for (const Match& mt : matches) {
    if (label[mt.track] != mt.walker) continue;
    prediction::TrackRecord& tr = out.perceived.tracks[mt.walker];
    tr.times_s.push_back(mt.t);
    tr.positions_m.push_back(mt.p);
    Vec2 truth;
    if (truth_at(out.truth.tracks[mt.walker], mt.t, 1e-6, &truth)) err += (mt.p - truth).norm();
    ++out.perceived_samples;
  }
  for (const auto& tr : out.truth.tracks) out.truth_samples += tr.times_s.size();
  out.mean_error_m = out.perceived_samples ? err / out.perceived_samples : NAN;
  std::erase_if(out.perceived.tracks, [](const auto& tr) { return tr.times_s.empty(); });
  return out;
}

}  // namespace rhap::sim
