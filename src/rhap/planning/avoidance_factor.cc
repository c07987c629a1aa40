#include "rhap/planning/avoidance_factor.h"

#include <algorithm>
#include <cmath>

#include "rhap/core/error.h"
#include "rhap/planning/hinge.h"

namespace rhap::planning {

template <int D>
MovingPoint<D>::MovingPoint(std::vector<double> times_s, std::vector<Vec<D>> positions_m)
    : times_s_(std::move(times_s)), positions_m_(std::move(positions_m)) {
  check(!times_s_.empty() && times_s_.size() == positions_m_.size(), "MovingPoint",
        "needs one or more samples with as many times as positions");
  for (size_t k = 0; k < times_s_.size(); ++k) {
    check(std::isfinite(times_s_[k]) && positions_m_[k].allFinite(), "MovingPoint",
          "sample " + std::to_string(k) + " is not finite");
    check(k == 0 || times_s_[k] > times_s_[k - 1], "MovingPoint",
          "times must increase strictly (sample " + std::to_string(k) + ")");
  }
}

template <int D>
Vec<D> MovingPoint<D>::at(double t_s) const {
  if (t_s <= times_s_.front()) return positions_m_.front();
  if (t_s >= times_s_.back()) return positions_m_.back();
  const size_t k = std::upper_bound(times_s_.begin(), times_s_.end(), t_s) - times_s_.begin();
  const double w = (t_s - times_s_[k - 1]) / (times_s_[k] - times_s_[k - 1]);
  return (1.0 - w) * positions_m_[k - 1] + w * positions_m_[k];
}

template <int D>
AvoidanceFactor<D>::AvoidanceFactor(int key, std::shared_ptr<const robot::RobotModel> robot,
                                    std::shared_ptr<const MovingPoint<D>> other, double t_s,
                                    double epsilon_m, double sigma)
    : graph::Factor({key}, robot ? static_cast<int>(robot->spheres().size()) : 0),
      robot_(std::move(robot)),
      other_(std::move(other)),
      t_s_(t_s),
      epsilon_m_(epsilon_m),
      sigma_(sigma) {
  check(robot_ != nullptr && other_ != nullptr, "AvoidanceFactor", "robot and point required");
  check(std::isfinite(t_s_), "AvoidanceFactor", "time must be finite");
  check(std::isfinite(epsilon_m_) && epsilon_m_ >= 0, "AvoidanceFactor",
        "epsilon_m must be finite and >= 0");
  check(std::isfinite(sigma_) && sigma_ > 0, "AvoidanceFactor", "sigma must be finite and > 0");
}

template <int D>
void AvoidanceFactor<D>::evaluate(const std::vector<const VecX*>& x, VecX* e,
                                  std::vector<MatX>* J) const {
  const int dof = robot_->dof();
  const VecX q = x[0]->head(dof);
  std::vector<Vec3> centres;
  std::vector<robot::Mat3X> J_p_q;
  robot_->sphere_centres(q, &centres, J ? &J_p_q : nullptr);
  const Vec<D> o = other_->at(t_s_);
  const auto& spheres = robot_->spheres();
  e->resize(dim());
  if (J) (*J)[0].setZero(dim(), 2 * dof);
  for (int s = 0; s < dim(); ++s) {
    const Vec<D> delta = centres[s].template head<D>() - o;
    const double dist = delta.norm();
    double dh_dd = 0.0;
    (*e)[s] = hinge(dist, epsilon_m_ + spheres[s].radius_m, &dh_dd) / sigma_;
    if (J && dh_dd != 0.0) {
      const Vec<D> u = dist > 0.0 ? Vec<D>(delta / dist) : Vec<D>(Vec<D>::UnitX());
      (*J)[0].block(s, 0, 1, dof) = dh_dd / sigma_ * u.transpose() * J_p_q[s].template topRows<D>();
    }
  }
}

template class MovingPoint<2>;
template class MovingPoint<3>;
template class AvoidanceFactor<2>;
template class AvoidanceFactor<3>;

}  // namespace rhap::planning
