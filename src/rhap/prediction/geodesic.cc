#include "rhap/prediction/geodesic.h"

#include <cmath>
#include <queue>

#include "rhap/core/error.h"

namespace rhap::prediction {

GoalGeodesics::GoalGeodesics(std::shared_ptr<const distance::DistanceField2> field,
                             const Vec2& min_m, const Vec2& max_m, GeodesicParams params)
    : field_(std::move(field)), params_(params) {
  const std::string where = "GoalGeodesics";
  check(field_ != nullptr, where, "needs an obstacle field");
  check(std::isfinite(params_.cell_m) && params_.cell_m > 0.0, where, "cell_m must be > 0");
  check(std::isfinite(params_.clearance_m) && params_.clearance_m >= 0.0, where,
        "clearance_m must be >= 0");
  check(min_m.allFinite() && max_m.allFinite() && (max_m.array() > min_m.array()).all(), where,
        "the box must be finite with max > min");
  Vec2i size;
  for (int a = 0; a < 2; ++a)
    size[a] = std::max<int64_t>(
        1, static_cast<int64_t>(std::ceil((max_m[a] - min_m[a]) / params_.cell_m)));
  check(size.prod() <= (int64_t{1} << 24), where, "the box needs too many cells");
  clearance_ = grid::Grid2<float>(
      grid::GridGeometry2::make(size, min_m + Vec2::Constant(0.5 * params_.cell_m), params_.cell_m,
                                where),
      0.0f);
  const auto& g = clearance_.geometry();
  for (int64_t l = 0; l < g.count(); ++l) {
    const Vec2i c = g.unravel(l);
    clearance_.at(c) = static_cast<float>(field_->distance(g.centre_m(c), nullptr));
  }
}

bool GoalGeodesics::walkable(const Vec2i& c) const {
  return clearance_.geometry().contains_index(c) && clearance_.at(c) >= params_.clearance_m;
}

bool GoalGeodesics::nearest_walkable(const Vec2& p, Vec2i* cell) const {
  const Vec2i c0 = clearance_.geometry().index_of(p);
  const int r = static_cast<int>(std::ceil(0.5 / params_.cell_m));
  double best = INFINITY;
  for (int di = -r; di <= r; ++di)
    for (int dj = -r; dj <= r; ++dj) {
      const Vec2i c = c0 + Vec2i(di, dj);
      const double d2 = di * di + dj * dj;
      if (d2 < best && walkable(c)) {
        best = d2;
        *cell = c;
      }
    }
  return std::isfinite(best);
}

std::shared_ptr<const GoalGeodesics::Distances> GoalGeodesics::distances_to(
    const Vec2i& goal) const {
  const auto& g = clearance_.geometry();
  const int64_t key = g.linear(goal);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = cache_.find(key);
    if (it != cache_.end()) return it->second;
  }
  auto D = std::make_shared<Distances>(g, INFINITY);
  using Item = std::pair<float, int64_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  D->at(goal) = 0.0f;
  open.push({0.0f, key});
  const float h = static_cast<float>(params_.cell_m);
  const float diag = h * std::sqrt(2.0f);
  while (!open.empty()) {
    const auto [d, l] = open.top();
    open.pop();
    const Vec2i c = g.unravel(l);
    if (d > D->at(c)) continue;
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj) {
        if (di == 0 && dj == 0) continue;
        const Vec2i n = c + Vec2i(di, dj);
        if (!walkable(n)) continue;
        const float nd = d + (di != 0 && dj != 0 ? diag : h);
        if (nd < D->at(n)) {
          D->at(n) = nd;
          open.push({nd, g.linear(n)});
        }
      }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  cache_[key] = D;
  return D;
}

bool GoalGeodesics::in_sight(const Vec2& a, const Vec2& b) const {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.5 * params_.cell_m))));
  for (int k = 0; k <= n; ++k)
    if (!walkable(clearance_.geometry().index_of(a + (b - a) * (static_cast<double>(k) / n))))
      return false;
  return true;
}

double GoalGeodesics::length(const std::vector<Vec2>& path) {
  double L = 0.0;
  for (size_t k = 1; k < path.size(); ++k) L += (path[k] - path[k - 1]).norm();
  return L;
}

std::vector<Vec2> GoalGeodesics::path(const Vec2& p, const Vec2& goal) const {
  check(p.allFinite() && goal.allFinite(), "GoalGeodesics::path", "non-finite point");
  Vec2i start, end;
  if (!nearest_walkable(p, &start) || !nearest_walkable(goal, &end)) return {p, goal};
  if (in_sight(p, goal)) return {p, goal};
  const std::shared_ptr<const Distances> D = distances_to(end);
  if (!std::isfinite(D->at(start))) return {p, goal};
  const auto& g = clearance_.geometry();
  std::vector<Vec2> cells = {p};
  Vec2i c = start;
  for (int guard = 0; c != end && guard < 100000; ++guard) {
    cells.push_back(g.centre_m(c));
    Vec2i best = c;
    float bd = D->at(c);
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj) {
        const Vec2i n = c + Vec2i(di, dj);
        if (g.contains_index(n) && D->at(n) < bd) {
          bd = D->at(n);
          best = n;
        }
      }
    if (best == c) break;
    c = best;
  }
  cells.push_back(goal);
  // Taut: from each corner, the last point of the first run of points in sight.
  std::vector<Vec2> out = {p};
  size_t a = 0;
  while (a + 1 < cells.size()) {
    size_t b = a + 1;
    for (size_t j = a + 2; j < cells.size() && in_sight(cells[a], cells[j]); ++j) b = j;
    out.push_back(cells[b]);
    a = b;
  }
  return out;
}

}  // namespace rhap::prediction
