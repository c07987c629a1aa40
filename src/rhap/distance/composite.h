#pragma once
// Predicted composite distance fields (paper, "Mapping – Predicted Composite Distance Fields"):
//   d(p, t) = min(d_static(p), min_j d_cyl(p; c_j(t), r(t)))
// with c_j(t), r(t) from predicted_people.h. The gradient is that of the minimising term.
// Two implementations answer the same TimedField3 interface:
//   LazyCompositeField          evaluates the min on demand; an update copies the predictions only.
//   MaterialisedCompositeField  writes n grids, grid k = min(static, cylinders at t0 + k·dt)
//                               within truncation_m of each cylinder, and interpolates them.
#include <memory>
#include <vector>

#include "rhap/distance/field.h"
#include "rhap/distance/grid_field.h"
#include "rhap/distance/predicted_people.h"

namespace rhap::distance {

class LazyCompositeField final : public TimedField3 {
 public:
  LazyCompositeField(std::shared_ptr<const DistanceField3> static_field,
                     const CompositeParams& params = {});
  // A snapshot: the static field with these predictions (validated; rhap::Error on bad input).
  LazyCompositeField(std::shared_ptr<const DistanceField3> static_field,
                     const CompositeParams& params, Predictions predictions);

  // Replaces the predictions (validated; throws rhap::Error on bad input, keeping the old ones).
  void update(Predictions predictions);
  // Replaces the static part (a map that was updated); rhap::Error when null.
  void set_static_field(std::shared_ptr<const DistanceField3> static_field);

  double distance(const Vec3& p_m, double t_s, Vec3* J_d_p = nullptr) const override;

  const Predictions& predictions() const { return predictions_; }
  const CompositeParams& params() const { return params_; }

 private:
  std::shared_ptr<const DistanceField3> static_field_;
  CompositeParams params_;
  Predictions predictions_;
};

// Grid k holds min(static, every cylinder at t0 + k·dt) at each voxel centre within
// truncation_m of a cylinder's bounding box, and the static value elsewhere. Where the true
// composite is <= truncation_m the stored value equals it exactly: a voxel left at the static
// value s has every cylinder farther than truncation_m, so min(s, cyl) = s whenever
// min(s, cyl) <= truncation_m. Hinge costs with ε + r_sphere <= truncation_m therefore see the
// exact composite. Queries between voxel centres interpolate (as the static grid does); queries
// between t0 + k·dt and t0 + (k+1)·dt blend grids k and k+1 linearly; times outside
// [t0, t0 + (n−1)·dt] use the first / last grid. Outside the map the grid extension of
// grid_field.h applies to each grid.
class MaterialisedCompositeField final : public TimedField3 {
 public:
  MaterialisedCompositeField(std::shared_ptr<const GridDistanceField3> static_field,
                             const CompositeParams& params = {});

  // Rewrites the n grids (parallel over timesteps). Reuses its buffers: no allocation after the
  // first call. Throws rhap::Error on bad predictions, keeping the previous fields.
  void update(const Predictions& predictions);

  double distance(const Vec3& p_m, double t_s, Vec3* J_d_p = nullptr) const override;

  // Grid of timestep k (0 <= k < n) as a field.
  const GridDistanceField3& step_field(int k) const { return steps_[k]; }
  int num_steps() const { return params_.num_steps; }
  double t0_s() const { return t0_s_; }
  // Bytes written by the last update (for bandwidth figures).
  uint64_t bytes_written() const { return bytes_written_; }

 private:
  std::shared_ptr<const GridDistanceField3> static_field_;
  CompositeParams params_;
  std::vector<GridDistanceField3> steps_;
  double t0_s_ = 0.0;
  uint64_t bytes_written_ = 0;
};

}  // namespace rhap::distance
