#pragma once
// The distance-field interfaces every consumer (planning factors, the predictor) depends on.
// A DistanceField answers the signed distance d(p) in metres (> 0 free, < 0 inside obstacles) and
// optionally its gradient ∇d in metres per metre. A TimedField answers the same at an absolute
// time t (seconds, the same clock as trajectories), for predicted composite fields.
#include <memory>

#include "rhap/core/types.h"

namespace rhap::distance {

template <int D>
class DistanceField {
 public:
  virtual ~DistanceField() = default;
  // Signed distance at p_m; *J_d_p (when given) receives ∇d(p), metres per metre.
  virtual double distance(const Vec<D>& p_m, Vec<D>* J_d_p = nullptr) const = 0;
};

template <int D>
class TimedField {
 public:
  virtual ~TimedField() = default;
  // Signed distance at p_m and absolute time t_s; *J_d_p (when given) receives ∇_p d.
  virtual double distance(const Vec<D>& p_m, double t_s, Vec<D>* J_d_p = nullptr) const = 0;
};

// A static field seen as a timed field (the same answer at every time).
template <int D>
class StaticTimedField final : public TimedField<D> {
 public:
  explicit StaticTimedField(std::shared_ptr<const DistanceField<D>> field)
      : field_(std::move(field)) {}
  double distance(const Vec<D>& p_m, double /*t_s*/, Vec<D>* J_d_p = nullptr) const override {
    return field_->distance(p_m, J_d_p);
  }

 private:
  std::shared_ptr<const DistanceField<D>> field_;
};

using DistanceField2 = DistanceField<2>;
using DistanceField3 = DistanceField<3>;
using TimedField2 = TimedField<2>;
using TimedField3 = TimedField<3>;

}  // namespace rhap::distance
