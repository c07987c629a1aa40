#pragma once
// CLEAR-MOT metrics (Bernardin & Stiefelhagen 2008) for positions on the floor plane. Per frame
// t, ground-truth objects and hypotheses are matched one-to-one within match_threshold_m: a
// correspondence from the previous frame is kept while still within the threshold, the rest are
// paired by minimum-distance assignment; a ground-truth object matched to a different hypothesis
// id than its last one is an identity switch. Over the sequence
//   MOTP = Σ d_i / Σ c_t  (metres),   MOTA = 1 − Σ (FN_t + FP_t + IDSW_t) / Σ GT_t,
//   FP % = Σ FP_t / Σ GT_t,           FN % = Σ FN_t / Σ GT_t.
// Frames with only detections (no ids) can be scored too: give each hypothesis id −1 and no
// identity switches are counted (what the paper did: it did not track between frames).
#include <map>
#include <vector>

#include "rhap/core/types.h"

namespace rhap::perception {

struct MotObject {
  int id = -1;  // −1: no identity (detections without tracking)
  Vec2 position_m = Vec2::Zero();
};

struct ClearMotParams {
  double match_threshold_m = 0.5;  // a hypothesis farther than this from the truth is no match

  template <class V>
  void visit(V& v) {
    v.field("match_threshold_m", match_threshold_m,
            "a hypothesis farther than this from the truth is no match");
  }
};

struct ClearMotResult {
  int frames = 0;
  int64_t ground_truth = 0;  // Σ GT_t
  int64_t matches = 0;       // Σ c_t
  int64_t false_positives = 0, false_negatives = 0, id_switches = 0;
  double distance_sum_m = 0.0;
  double motp_m() const { return matches ? distance_sum_m / matches : NAN; }
  double mota() const {
    return ground_truth
               ? 1.0 - double(false_negatives + false_positives + id_switches) / ground_truth
               : NAN;
  }
  double fp_rate() const { return ground_truth ? double(false_positives) / ground_truth : NAN; }
  double fn_rate() const { return ground_truth ? double(false_negatives) / ground_truth : NAN; }
};

class ClearMot {
 public:
  explicit ClearMot(ClearMotParams params = {});
  // Scores one frame. Throws rhap::Error for non-finite positions or duplicate truth ids.
  void add_frame(const std::vector<MotObject>& truth, const std::vector<MotObject>& hypotheses);
  const ClearMotResult& result() const { return result_; }

 private:
  ClearMotParams params_;
  ClearMotResult result_;
  std::map<int, int> last_match_;  // truth id → hypothesis id it was last matched to
};

}  // namespace rhap::perception
