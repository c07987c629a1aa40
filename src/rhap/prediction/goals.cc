#include "rhap/prediction/goals.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "rhap/core/error.h"

namespace rhap::prediction {
namespace {

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

}  // namespace

void GoalMapParams::validate(const std::string& where) const {
  auto positive = [&](double v, const char* name) { check_positive(v, where, name); };
  auto non_negative = [&](double v, const char* name) { check_non_negative(v, where, name); };
  positive(cell_size_m, "cell_size_m");
  positive(speed_threshold_mps, "speed_threshold_mps");
  check(std::isfinite(goal_fraction) && goal_fraction >= 0.0 && goal_fraction < 1.0, where,
        "goal_fraction = " + format_number(goal_fraction) + " must be in [0, 1)");
  non_negative(min_goal_visits, "min_goal_visits");
  non_negative(semantic_merge_radius_m, "semantic_merge_radius_m");
  non_negative(semantic_relative_weight, "semantic_relative_weight");
}

GoalMap::GoalMap(const grid::GridGeometry2& area, GoalMapParams params) : params_(params) {
  params_.validate("GoalMap");
  area.validate("GoalMap area");
  visits_ = grid::Grid2<float>(area, 0.0f);
}

GoalMap GoalMap::covering(const Vec2& min_m, const Vec2& max_m, GoalMapParams params) {
  params.validate("GoalMap::covering");
  // A flat box (every track on one line, or a single point) is one cell wide on that axis.
  check(finite(min_m) && finite(max_m) && (max_m.array() >= min_m.array()).all(),
        "GoalMap::covering", "the box must be finite with max >= min on both axes");
  const double c = params.cell_size_m;
  Vec2i size;
  for (int a = 0; a < 2; ++a)
    size[a] = std::max<int64_t>(1, static_cast<int64_t>(std::ceil((max_m[a] - min_m[a]) / c)));
  const Vec2 origin = min_m + Vec2::Constant(0.5 * c);
  return GoalMap(grid::GridGeometry2::make(size, origin, c, "GoalMap::covering"), params);
}

void GoalMap::observe(const Vec2& p_m, double speed_mps) {
  check(finite(p_m), "GoalMap::observe", "position is not finite");
  check(std::isfinite(speed_mps) && speed_mps >= 0.0, "GoalMap::observe",
        "speed_mps = " + format_number(speed_mps) + " must be finite and >= 0");
  if (speed_mps >= params_.speed_threshold_mps) return;
  const Vec2i idx = visits_.geometry().index_of(p_m);
  if (!visits_.geometry().contains_index(idx)) {
    ++outside_samples_;
    return;
  }
  visits_.at(idx) += 1.0f;
  ++counted_samples_;
}

void GoalMap::observe(const std::vector<TrackSample>& s) {
  const size_t n = s.size();
  if (n < 2) return;
  for (size_t k = 0; k < n; ++k) {
    const size_t a = k == 0 ? 0 : k - 1;
    const size_t b = k + 1 == n ? n - 1 : k + 1;
    const double dt = s[b].t_s - s[a].t_s;
    check(std::isfinite(dt) && dt > 0.0, "GoalMap::observe",
          "track timestamps must be finite and increasing (sample " + std::to_string(k) + ")");
    observe(s[k].p_m, (s[b].p_m - s[a].p_m).norm() / dt);
  }
}

void GoalMap::observe(const TrackHistory& track) {
  observe(std::vector<TrackSample>(track.samples().begin(), track.samples().end()));
}

void GoalMap::set_semantic_goals(const std::vector<Vec2>& goals_m) {
  for (size_t i = 0; i < goals_m.size(); ++i)
    check(finite(goals_m[i]), "GoalMap::set_semantic_goals",
          "goal " + std::to_string(i) + " is not finite");
  semantic_ = goals_m;
}

void GoalMap::clear_visits() {
  visits_.fill(0.0f);
  outside_samples_ = 0;
  counted_samples_ = 0;
}

double GoalMap::max_visits() const {
  float m = 0.0f;
  for (float v : visits_.values()) m = std::max(m, v);
  return m;
}

std::vector<Goal> GoalMap::goals() const {
  const grid::GridGeometry2& g = visits_.geometry();
  const double n_max = max_visits();
  std::vector<Goal> out;
  if (n_max > 0.0) {
    const double threshold = params_.goal_fraction * n_max;
    auto is_goal = [&](int64_t l) {
      const double v = visits_[l];
      return v > threshold && v >= params_.min_goal_visits;
    };
    // Flood-fill 8-connected groups of goal cells (cells in linear order: deterministic).
    std::vector<char> seen(static_cast<size_t>(visits_.count()), 0);
    std::vector<int64_t> stack;
    for (int64_t l = 0; l < visits_.count(); ++l) {
      if (seen[static_cast<size_t>(l)] || !is_goal(l)) continue;
      Goal goal;
      goal.discovered = true;
      Vec2 weighted = Vec2::Zero();
      stack.assign(1, l);
      seen[static_cast<size_t>(l)] = 1;
      while (!stack.empty()) {
        const int64_t c = stack.back();
        stack.pop_back();
        const Vec2i idx = g.unravel(c);
        const double v = visits_[c];
        goal.visits += v;
        weighted += v * g.centre_m(idx);
        for (int64_t dy = -1; dy <= 1; ++dy) {
          for (int64_t dx = -1; dx <= 1; ++dx) {
            const Vec2i nb = idx + Vec2i(dx, dy);
            if (!g.contains_index(nb)) continue;
            const int64_t nl = g.linear(nb);
            if (seen[static_cast<size_t>(nl)] || !is_goal(nl)) continue;
            seen[static_cast<size_t>(nl)] = 1;
            stack.push_back(nl);
          }
        }
      }
      goal.position_m = weighted / goal.visits;
      out.push_back(goal);
    }
  }
  const size_t discovered = out.size();
  double mean_visits = 0.0;
  for (const Goal& goal : out) mean_visits += goal.visits;
  if (discovered > 0) mean_visits /= static_cast<double>(discovered);
  for (const Vec2& s : semantic_) {
    bool merged = false;
    for (size_t k = 0; k < discovered; ++k) {
      if ((out[k].position_m - s).norm() <= params_.semantic_merge_radius_m) {
        out[k].semantic = true;
        merged = true;
        break;
      }
    }
    if (merged) continue;
    Goal goal;
    goal.position_m = s;
    goal.semantic = true;
    goal.visits = discovered > 0 ? params_.semantic_relative_weight * mean_visits : 1.0;
    out.push_back(goal);
  }
  double total = 0.0;
  for (const Goal& goal : out) total += goal.visits;
  for (Goal& goal : out)
    goal.prior = total > 0.0 ? goal.visits / total : 1.0 / static_cast<double>(out.size());
  return out;
}

std::vector<Vec2> GoalMap::goal_positions() const {
  std::vector<Vec2> p;
  for (const Goal& g : goals()) p.push_back(g.position_m);
  return p;
}

std::vector<double> GoalMap::goal_priors() const {
  std::vector<double> p;
  for (const Goal& g : goals()) p.push_back(g.prior);
  return p;
}

}  // namespace rhap::prediction
