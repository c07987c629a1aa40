#include "rhap/perception/clear_mot.h"

#include <set>

#include "rhap/core/error.h"
#include "rhap/perception/assignment.h"

namespace rhap::perception {

ClearMot::ClearMot(ClearMotParams params) : params_(params) {
  check_positive(params_.match_threshold_m, "CLEAR-MOT params", "match_threshold_m");
}

void ClearMot::add_frame(const std::vector<MotObject>& truth, const std::vector<MotObject>& hyp) {
  std::set<int> seen;
  for (const MotObject& o : truth) {
    check(o.position_m.allFinite(), "CLEAR-MOT", "a ground-truth position is not finite");
    check(seen.insert(o.id).second, "CLEAR-MOT",
          "ground-truth id " + std::to_string(o.id) + " appears twice in one frame");
  }
  for (const MotObject& o : hyp)
    check(o.position_m.allFinite(), "CLEAR-MOT", "a hypothesis position is not finite");
  const double T = params_.match_threshold_m;
  const int n = static_cast<int>(truth.size()), m = static_cast<int>(hyp.size());
  std::vector<int> match(n, -1);
  std::vector<char> hyp_used(m, 0);
  // 1. Keep last frame's correspondences that are still valid.
  for (int i = 0; i < n; ++i) {
    auto it = last_match_.find(truth[i].id);
    if (it == last_match_.end() || it->second < 0) continue;
    for (int j = 0; j < m; ++j)
      if (!hyp_used[j] && hyp[j].id == it->second &&
          (truth[i].position_m - hyp[j].position_m).norm() <= T) {
        match[i] = j;
        hyp_used[j] = 1;
        break;
      }
  }
  // 2. Pair the rest by minimum distance.
  std::vector<int> rows, cols;
  for (int i = 0; i < n; ++i)
    if (match[i] < 0) rows.push_back(i);
  for (int j = 0; j < m; ++j)
    if (!hyp_used[j]) cols.push_back(j);
  MatX cost(rows.size(), cols.size());
  for (size_t a = 0; a < rows.size(); ++a)
    for (size_t b = 0; b < cols.size(); ++b)
      cost(a, b) = (truth[rows[a]].position_m - hyp[cols[b]].position_m).norm();
  const std::vector<int> pairs = assign_min_cost(cost, T);
  for (size_t a = 0; a < rows.size(); ++a)
    if (pairs[a] >= 0) {
      const int i = rows[a], j = cols[pairs[a]];
      match[i] = j;
      hyp_used[j] = 1;
      // 3. An identity switch: this truth was last matched to another hypothesis id.
      auto it = last_match_.find(truth[i].id);
      if (hyp[j].id >= 0 && it != last_match_.end() && it->second >= 0 && it->second != hyp[j].id)
        ++result_.id_switches;
    }
  // Counts.
  result_.frames += 1;
  result_.ground_truth += n;
  for (int i = 0; i < n; ++i) {
    if (match[i] < 0) {
      ++result_.false_negatives;
      continue;
    }
    ++result_.matches;
    result_.distance_sum_m += (truth[i].position_m - hyp[match[i]].position_m).norm();
    last_match_[truth[i].id] = hyp[match[i]].id;
  }
  for (int j = 0; j < m; ++j) result_.false_positives += !hyp_used[j];
}

}  // namespace rhap::perception
