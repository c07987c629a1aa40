#include "rhap/perception/person_tracker.h"

#include <Eigen/LU>
#include <cmath>

#include "rhap/core/error.h"
#include "rhap/perception/assignment.h"

namespace rhap::perception {

void TrackerParams::validate() const {
  const std::string where = "tracker params";
  check_positive(gate_m, where, "gate_m");
  check_non_negative(gate_growth_mps, where, "gate_growth_mps");
  check(confirm_hits >= 1, where, "confirm_hits must be ≥ 1");
  check_positive(max_unseen_s, where, "max_unseen_s");
  check_positive(acceleration_sigma_mps2, where, "acceleration_sigma_mps2");
  check_positive(measurement_sigma_m, where, "measurement_sigma_m");
  check_positive(initial_speed_sigma_mps, where, "initial_speed_sigma_mps");
  check_positive(max_speed_mps, where, "max_speed_mps");
}

PersonTracker::PersonTracker(TrackerParams params) : params_(params) { params_.validate(); }

void PersonTracker::predict(Filter& f, double t_s) const {
  const double dt = t_s - f.t_s;
  if (dt <= 0.0) return;
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F(0, 2) = F(1, 3) = dt;
  const double q = params_.acceleration_sigma_mps2 * params_.acceleration_sigma_mps2;
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
  for (int a = 0; a < 2; ++a) {
    Q(a, a) = q * dt * dt * dt * dt / 4.0;
    Q(a, a + 2) = Q(a + 2, a) = q * dt * dt * dt / 2.0;
    Q(a + 2, a + 2) = q * dt * dt;
  }
  f.x = F * f.x;
  f.P = F * f.P * F.transpose() + Q;
  f.t_s = t_s;
}

std::vector<int> PersonTracker::update(double t_s, const std::vector<Vec2>& z) {
  return update(t_s, z, Refine{});
}

std::vector<int> PersonTracker::update(double t_s, const std::vector<Vec2>& z,
                                       const Refine& refine) {
  check(std::isfinite(t_s), "tracker", "time must be finite");
  check(t_s >= last_t_s_, "tracker",
        "time " + format_number(t_s) + " s is before the previous update at " +
            format_number(last_t_s_) + " s");
  for (size_t k = 0; k < z.size(); ++k)
    check(z[k].allFinite(), "tracker", "detection " + std::to_string(k) + " is not finite");
  last_t_s_ = t_s;
  // Drop tracks unseen for too long.
  for (size_t i = tracks_.size(); i-- > 0;)
    if (t_s - tracks_[i].last_seen_s > params_.max_unseen_s) {
      tracks_.erase(tracks_.begin() + i);
      filters_.erase(filters_.begin() + i);
    }
  for (Filter& f : filters_) predict(f, t_s);
  // Gated assignment: the gate of track i is gate_m + growth·(time unseen).
  const int n = static_cast<int>(tracks_.size()), m = static_cast<int>(z.size());
  MatX cost(n, m);
  for (int i = 0; i < n; ++i) {
    const double gate = params_.gate_m + params_.gate_growth_mps * (t_s - tracks_[i].last_seen_s);
    for (int j = 0; j < m; ++j) {
      const double d = (filters_[i].x.head<2>() - z[j]).norm();
      cost(i, j) = d <= gate ? d : INFINITY;
    }
  }
  const std::vector<int> match = assign_min_cost(cost, INFINITY);
  std::vector<int> ids(m, -1);
  const double r = params_.measurement_sigma_m * params_.measurement_sigma_m;
  for (int i = 0; i < n; ++i) {
    const int j = match[i];
    if (j < 0) continue;
    Filter& f = filters_[i];
    // Kalman update with H = [I 0].
    const Eigen::Matrix2d S = f.P.topLeftCorner<2, 2>() + r * Eigen::Matrix2d::Identity();
    const Eigen::Matrix<double, 4, 2> K = f.P.leftCols<2>() * S.inverse();
    const Vec2 zj = refine ? refine(j, f.x.tail<2>()) : z[j];
    check(zj.allFinite(), "tracker", "refined detection " + std::to_string(j) + " is not finite");
    f.x += K * (zj - f.x.head<2>());
    f.P = (Eigen::Matrix4d::Identity() - K * Eigen::Matrix<double, 2, 4>::Identity()) * f.P;
    const double speed = f.x.tail<2>().norm();
    if (speed > params_.max_speed_mps) f.x.tail<2>() *= params_.max_speed_mps / speed;
    PersonTrack& t = tracks_[i];
    t.last_seen_s = t_s;
    t.hits += 1;
    t.confirmed = t.confirmed || t.hits >= params_.confirm_hits;
    ids[j] = t.id;
  }
  for (int i = 0; i < n; ++i) {
    tracks_[i].position_m = filters_[i].x.head<2>();
    tracks_[i].velocity_mps = filters_[i].x.tail<2>();
  }
  // Births.
  for (int j = 0; j < m; ++j) {
    if (ids[j] >= 0) continue;
    Filter f;
    f.x << z[j], 0.0, 0.0;
    f.P = Eigen::Matrix4d::Zero();
    f.P(0, 0) = f.P(1, 1) = r;
    f.P(2, 2) = f.P(3, 3) = params_.initial_speed_sigma_mps * params_.initial_speed_sigma_mps;
    f.t_s = t_s;
    PersonTrack t;
    t.id = next_id_++;
    t.position_m = z[j];
    t.last_seen_s = t_s;
    t.hits = 1;
    t.confirmed = params_.confirm_hits <= 1;
    tracks_.push_back(t);
    filters_.push_back(f);
    ids[j] = t.id;
  }
  return ids;
}

std::vector<PersonTrack> PersonTracker::confirmed(double t_s) const {
  std::vector<PersonTrack> out;
  for (size_t i = 0; i < tracks_.size(); ++i) {
    if (!tracks_[i].confirmed) continue;
    PersonTrack t = tracks_[i];
    const double dt = std::max(0.0, t_s - filters_[i].t_s);
    t.position_m = filters_[i].x.head<2>() + dt * filters_[i].x.tail<2>();
    out.push_back(t);
  }
  return out;
}

}  // namespace rhap::perception
