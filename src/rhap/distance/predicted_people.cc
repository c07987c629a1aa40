#include "rhap/distance/predicted_people.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "rhap/core/error.h"

namespace rhap::distance {

void CompositeParams::validate() const {
  check(num_steps >= 1, "CompositeParams", "num_steps must be >= 1");
  check(std::isfinite(dt_s) && dt_s > 0.0, "CompositeParams", "dt_s must be finite and > 0");
  check(std::isfinite(radius_growth_mps) && radius_growth_mps >= 0.0, "CompositeParams",
        "radius_growth_mps must be finite and >= 0");
  check(std::isfinite(person.radius_m) && person.radius_m > 0.0, "CompositeParams",
        "person.radius_m must be finite and > 0");
  check(std::isfinite(person.height_m) && person.height_m > 0.0, "CompositeParams",
        "person.height_m must be finite and > 0");
  check(std::isfinite(person.base_z_m), "CompositeParams", "person.base_z_m must be finite");
  check(std::isfinite(truncation_m) && truncation_m > 0.0, "CompositeParams",
        "truncation_m must be finite and > 0");
}

void Predictions::validate() const {
  check(std::isfinite(t0_s), "Predictions", "t0_s must be finite");
  for (size_t j = 0; j < people.size(); ++j) {
    const std::string who = "Predictions: person " + std::to_string(j);
    check(!people[j].positions_m.empty(), who, "has no predicted positions (need at least one)");
    for (size_t k = 0; k < people[j].positions_m.size(); ++k) {
      check(people[j].positions_m[k].allFinite(), who,
            "position " + std::to_string(k) + " is not finite");
    }
  }
}

VerticalCylinder person_cylinder_at(const Predictions& predictions, size_t person,
                                    const CompositeParams& params, double t_s) {
  const std::vector<Vec2>& pos = predictions.people[person].positions_m;
  const double horizon_s = (params.num_steps - 1) * params.dt_s;
  const double tau = std::clamp(t_s - predictions.t0_s, 0.0, horizon_s);
  const double s = tau / params.dt_s;
  const size_t last = pos.size() - 1;
  const size_t k0 = std::min(static_cast<size_t>(std::floor(s)), last);
  const size_t k1 = std::min(k0 + 1, last);
  const double w = k0 == k1 ? 0.0 : s - static_cast<double>(k0);
  VerticalCylinder c;
  c.centre_xy_m = (1.0 - w) * pos[k0] + w * pos[k1];
  c.radius_m = params.person.radius_m + params.radius_growth_mps * tau;
  c.height_m = params.person.height_m;
  c.base_z_m = params.person.base_z_m;
  return c;
}

}  // namespace rhap::distance
