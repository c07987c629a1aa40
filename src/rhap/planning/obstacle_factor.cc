#include "rhap/planning/obstacle_factor.h"

#include <cmath>

#include "rhap/core/error.h"
#include "rhap/planning/hinge.h"

namespace rhap::planning {

template <int D>
void sphere_hinges(const robot::RobotModel& robot, const distance::TimedField<D>& field, double t_s,
                   double epsilon_m, const VecX& q, VecX* h, MatX* J_h_q, VecX* distances_m) {
  const auto& spheres = robot.spheres();
  const int n = static_cast<int>(spheres.size());
  thread_local std::vector<Vec3> centres;  // scratch reused across calls (no allocation)
  thread_local std::vector<robot::Mat3X> J_p_q;
  thread_local std::vector<Vec<D>> grads;
  thread_local std::vector<double> slopes;
  h->resize(n);
  if (distances_m) distances_m->resize(n);
  if (!J_h_q) {
    robot.sphere_centres(q, &centres, nullptr);
    for (int s = 0; s < n; ++s) {
      const double d = field.distance(centres[s].template head<D>(), t_s, nullptr);
      if (distances_m) (*distances_m)[s] = d - spheres[s].radius_m;
      (*h)[s] = hinge(d, epsilon_m + spheres[s].radius_m);
    }
    return;
  }
  // With Jacobians: the field is asked (value and gradient) as forward kinematics reaches each
  // sphere, and only spheres inside their hinge band get a kinematic Jacobian.
  grads.resize(n);
  slopes.resize(n);
  struct Visitor final : robot::SphereVisitor {
    const distance::TimedField<D>* field;
    const std::vector<robot::BodySphere>* spheres;
    double t_s, epsilon_m;
    VecX *h, *distances_m;
    bool visit(int s, const Vec3& p_m) override {
      const double d = field->distance(p_m.template head<D>(), t_s, &grads[s]);
      if (distances_m) (*distances_m)[s] = d - (*spheres)[s].radius_m;
      (*h)[s] = hinge(d, epsilon_m + (*spheres)[s].radius_m, &slopes[s]);
      return slopes[s] != 0.0;
    }
  } visitor;
  visitor.field = &field;
  visitor.spheres = &spheres;
  visitor.t_s = t_s;
  visitor.epsilon_m = epsilon_m;
  visitor.h = h;
  visitor.distances_m = distances_m;
  robot.sphere_centres_visit(q, &centres, &J_p_q, &visitor);
  J_h_q->setZero(n, robot.dof());
  for (int s = 0; s < n; ++s) {
    if (slopes[s] != 0.0) {
      J_h_q->row(s) = slopes[s] * grads[s].transpose() * J_p_q[s].template topRows<D>();
    }
  }
}

template <int D>
ObstacleFactor<D>::ObstacleFactor(int key, std::shared_ptr<const robot::RobotModel> robot,
                                  std::shared_ptr<const distance::TimedField<D>> field, double t_s,
                                  const ObstacleCostParams& params)
    : graph::Factor({key}, robot ? static_cast<int>(robot->spheres().size()) : 0),
      robot_(std::move(robot)),
      field_(std::move(field)),
      t_s_(t_s),
      params_(params) {
  check(robot_ != nullptr && field_ != nullptr, "ObstacleFactor", "robot and field are required");
  check(std::isfinite(t_s_), "ObstacleFactor", "time must be finite");
  check(std::isfinite(params_.epsilon_m) && params_.epsilon_m >= 0.0, "ObstacleFactor",
        "epsilon_m must be finite and >= 0");
  check(std::isfinite(params_.sigma) && params_.sigma > 0.0, "ObstacleFactor",
        "sigma must be finite and > 0");
}

template <int D>
void ObstacleFactor<D>::evaluate_q(const VecX& q, VecX* e, MatX* J_e_q) const {
  sphere_hinges<D>(*robot_, *field_, t_s_, params_.epsilon_m, q, e, J_e_q);
  *e /= params_.sigma;
  if (J_e_q) *J_e_q /= params_.sigma;
}

template <int D>
void ObstacleFactor<D>::evaluate(const std::vector<const VecX*>& x, VecX* e,
                                 std::vector<MatX>* J) const {
  const int dof = robot_->dof();
  thread_local VecX q;
  thread_local MatX J_e_q;
  q = x[0]->head(dof);
  if (!J) {
    evaluate_q(q, e, nullptr);
    return;
  }
  evaluate_q(q, e, &J_e_q);
  MatX& Jx = (*J)[0];
  Jx.resize(dim(), 2 * dof);
  Jx.leftCols(dof) = J_e_q;
  Jx.rightCols(dof).setZero();
}

template class ObstacleFactor<2>;
template class ObstacleFactor<3>;
template void sphere_hinges<2>(const robot::RobotModel&, const distance::TimedField<2>&, double,
                               double, const VecX&, VecX*, MatX*, VecX*);
template void sphere_hinges<3>(const robot::RobotModel&, const distance::TimedField<3>&, double,
                               double, const VecX&, VecX*, MatX*, VecX*);

}  // namespace rhap::planning
