#include "rhap/robot/planar_arm.h"

#include <cmath>

#include "rhap/core/error.h"

namespace rhap::robot {
namespace {

DhArm make_arm(const PlanarArmParams& p) {
  const std::string who = "PlanarArm " + p.name;
  check(!p.link_lengths_m.empty(), who, "needs at least one link");
  std::vector<DhRow> rows;
  for (size_t i = 0; i < p.link_lengths_m.size(); ++i) {
    check(std::isfinite(p.link_lengths_m[i]) && p.link_lengths_m[i] > 0.0, who,
          "link_lengths_m[" + std::to_string(i) + "] must be finite and > 0");
    rows.push_back(DhRow{p.link_lengths_m[i], 0.0, 0.0, 0.0});
  }
  return DhArm(rows);
}

}  // namespace

PlanarArm::PlanarArm(const PlanarArmParams& params) : params_(params), arm_(make_arm(params)) {
  const std::string who = "PlanarArm " + params_.name;
  check(params_.spheres_per_link >= 1, who, "spheres_per_link must be >= 1");
  check(std::isfinite(params_.sphere_radius_m) && params_.sphere_radius_m >= 0.0, who,
        "sphere_radius_m must be finite and >= 0");
  check(params_.base_xy_m.allFinite(), who, "base_xy_m must be finite");
  base_ = translation(Vec3(params_.base_xy_m.x(), params_.base_xy_m.y(), 0.0));
  const int n = params_.spheres_per_link;
  for (int k = 0; k < arm_.dof(); ++k) {
    const double L = params_.link_lengths_m[k];
    for (int i = 0; i < n; ++i) {
      // Link k spans x ∈ [−L, 0] in its own frame.
      spheres_.push_back(
          BodySphere{k, Vec3(-L * (1.0 - double(i + 1) / n), 0.0, 0.0), params_.sphere_radius_m});
    }
  }
  limits_ = complete_limits(params_.limits, arm_.dof(), who);
}

std::vector<std::string> PlanarArm::joint_names() const {
  std::vector<std::string> names;
  for (int i = 0; i < arm_.dof(); ++i) names.push_back("joint" + std::to_string(i));
  return names;
}

std::vector<Pose3> PlanarArm::link_poses(const VecX& q) const {
  check_configuration(q, arm_.dof(), params_.name);
  std::vector<Pose3> frames;
  arm_.link_poses(q, base_, &frames);
  return frames;
}

void PlanarArm::sphere_centres(const VecX& q, std::vector<Vec3>* centres,
                               std::vector<Mat3X>* J_p_q) const {
  check_configuration(q, arm_.dof(), params_.name);
  std::vector<Pose3> frames;
  arm_.link_poses(q, base_, &frames);
  centres->resize(spheres_.size());
  if (J_p_q) J_p_q->resize(spheres_.size());
  for (size_t s = 0; s < spheres_.size(); ++s) {
    const BodySphere& b = spheres_[s];
    (*centres)[s] = frames[b.link] * b.centre_m;
    if (J_p_q) {
      (*J_p_q)[s].resize(3, arm_.dof());
      arm_.point_jacobian(base_, frames, b.link, (*centres)[s], (*J_p_q)[s]);
    }
  }
}

PlanarArm planar_arm(int n_links) {
  check(n_links >= 1, "planar_arm", "n_links must be >= 1, got " + std::to_string(n_links));
  PlanarArmParams p;
  p.link_lengths_m.assign(n_links, 0.5);
  p.name = "planar_arm" + std::to_string(n_links);
  return PlanarArm(p);
}

}  // namespace rhap::robot
