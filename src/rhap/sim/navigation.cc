#include "rhap/sim/navigation.h"

#include <algorithm>
#include <cmath>
#include <queue>

#include "rhap/core/error.h"

namespace rhap::sim {
namespace {

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

}  // namespace

NavigationField::NavigationField(const grid::Grid<float, 2>& sdf, const Vec2& goal_m,
                                 const NavigationParams& params)
    : params_(params), goal_m_(goal_m), sdf_(sdf), dist_(sdf.geometry(), INFINITY) {
  const std::string where = "NavigationField";
  check(std::isfinite(params.clearance_m) && params.clearance_m >= 0, where,
        "clearance_m must be >= 0");
  check(std::isfinite(params.lookahead_m) && params.lookahead_m > 0, where,
        "lookahead_m must be > 0");
  check(std::isfinite(params.band_penalty) && params.band_penalty >= 0, where,
        "band_penalty must be >= 0");
  check(std::isfinite(params.approach_radius_m) && params.approach_radius_m >= 0 &&
            std::isfinite(params.approach_clearance_m) && params.approach_clearance_m >= 0,
        where, "approach_radius_m and approach_clearance_m must be >= 0");
  check(goal_m.allFinite(), where, "goal is not finite");
  const auto& g = sdf.geometry();
  const Veci<2> gi = g.index_of(goal_m);
  check(g.contains_index(gi), where,
        "goal (" + format_number(goal_m.x()) + ", " + format_number(goal_m.y()) +
            ") lies outside the floor grid");
  check(sdf.at(gi) >= params.approach_clearance_m, where,
        "goal (" + format_number(goal_m.x()) + ", " + format_number(goal_m.y()) +
            ") lies inside or within " + format_number(params.approach_clearance_m) +
            " m of an obstacle");
  // Edge cost multiplier of a cell: 1 on the walkable set, growing to 1 + band_penalty inside the
  // clearance band, infinite in obstacles.
  const auto weight = [&](const Veci<2>& c) -> double {
    const double d = sdf.at(c);
    if (d >= params_.clearance_m) return 1.0;
    if (d >= params_.approach_clearance_m &&
        (g.centre_m(c) - goal_m).norm() <= params_.approach_radius_m)
      return 1.0;
    if (d < 0.0) return INFINITY;
    return 1.0 + params_.band_penalty * (params_.clearance_m - d) / params_.clearance_m;
  };
  const double h = g.voxel_size_m.x();
  check(std::abs(g.voxel_size_m.y() - h) < 1e-12, where, "the floor grid needs square cells");
  using Item = std::pair<double, int64_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  // Dijkstra in double precision (a float comparison would drop re-queued nodes), stored as float.
  std::vector<double> dist(static_cast<size_t>(g.count()), INFINITY);
  const int64_t src = g.linear(gi);
  dist[src] = (g.centre_m(gi) - goal_m).norm();
  open.push({dist[src], src});
  while (!open.empty()) {
    const auto [d, l] = open.top();
    open.pop();
    if (d > dist[l]) continue;
    const Veci<2> c = g.unravel(l);
    for (int k = 0; k < 8; ++k) {
      const Veci<2> n(c.x() + kDx[k], c.y() + kDy[k]);
      if (!g.contains_index(n)) continue;
      double w = weight(n);
      if (k >= 4)  // a diagonal move pays for the cells whose corner it cuts
        w = std::max(
            {w, weight(Veci<2>(c.x() + kDx[k], c.y())), weight(Veci<2>(c.x(), c.y() + kDy[k]))});
      if (!std::isfinite(w)) continue;
      const double nd = d + w * (k < 4 ? h : h * M_SQRT2);
      const int64_t nl = g.linear(n);
      if (nd < dist[nl]) {
        dist[nl] = nd;
        open.push({nd, nl});
      }
    }
  }
  for (int64_t l = 0; l < g.count(); ++l) dist_[l] = static_cast<float>(dist[l]);
}

double NavigationField::distance_m(const Vec2& p_m) const {
  const auto& g = dist_.geometry();
  const Veci<2> c = g.index_of(p_m);
  if (!g.contains_index(c)) return INFINITY;
  return dist_.at(c) + (p_m - g.centre_m(c)).norm();
}

Vec2 NavigationField::direction(const Vec2& p_m) const {
  const auto& g = dist_.geometry();
  Veci<2> c = g.index_of(p_m);
  const Vec2 straight = goal_m_ - p_m;
  const auto unit = [](const Vec2& v) -> Vec2 {
    const double n = v.norm();
    return n > 1e-12 ? Vec2(v / n) : Vec2::Zero();
  };
  if (!g.contains_index(c)) return unit(straight);
  if (!std::isfinite(dist_.at(c))) {
    // Off the walkable set (pushed by someone): head for the best reachable cell nearby.
    const int r = static_cast<int>(std::ceil(1.0 / g.voxel_size_m.x()));
    double best = INFINITY;
    Vec2 target = goal_m_;
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        const Veci<2> n(c.x() + dx, c.y() + dy);
        if (!g.contains_index(n) || !std::isfinite(dist_.at(n))) continue;
        const double cost = dist_.at(n) + 3.0 * (g.centre_m(n) - p_m).norm();
        if (cost < best) {
          best = cost;
          target = g.centre_m(n);
        }
      }
    }
    return unit(target - p_m);
  }
  const int steps = std::max(1, static_cast<int>(params_.lookahead_m / g.voxel_size_m.x()));
  // Line of sight from p to a cell: the segment keeps at least min(0.8·clearance, d(p)) from
  // obstacles (sampled every half cell), so the steering target never lies behind a corner.
  const auto sdf_at = [&](const Vec2& q) {
    const Veci<2> i = g.index_of(q);
    return g.contains_index(i) ? static_cast<double>(sdf_.at(i)) : -1.0;
  };
  const double need = std::min(0.8 * params_.clearance_m, sdf_at(p_m) - 0.05);
  const auto visible = [&](const Veci<2>& cell) {
    const Vec2 q = g.centre_m(cell);
    const double len = (q - p_m).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / (0.5 * g.voxel_size_m.x()))));
    for (int i = 1; i <= n; ++i)
      if (sdf_at(p_m + (q - p_m) * (static_cast<double>(i) / n)) < need) return false;
    return true;
  };
  Veci<2> aim = c;
  for (int s = 0; s < steps; ++s) {
    Veci<2> best = c;
    float best_d = dist_.at(c);
    for (int k = 0; k < 8; ++k) {
      const Veci<2> n(c.x() + kDx[k], c.y() + kDy[k]);
      if (g.contains_index(n) && dist_.at(n) < best_d) {
        best_d = dist_.at(n);
        best = n;
      }
    }
    if (best == c) break;  // the goal's cell
    c = best;
    if (s > 0 && !visible(c)) break;  // the first step down is always taken
    aim = c;
  }
  const Vec2 target = dist_.at(aim) <= g.voxel_size_m.x() ? goal_m_ : g.centre_m(aim);
  return unit(target - p_m);
}

}  // namespace rhap::sim
