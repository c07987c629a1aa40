#pragma once
// Predicted positions of people, the input of composite fields. Person j is predicted at
// t0_s + k·dt_s for k = 0 … K_j − 1 (k = 0 is the latest observation). At time t, with
// τ = clamp(t − t0, 0, (n − 1)·dt): the position is linearly interpolated between the predictions
// around τ/dt (the last prediction is held once they run out, as are times beyond the horizon of
// n steps), and the cylinder radius is radius_m + radius_growth_mps·τ (uncertainty growing with
// prediction time, as the paper proposes; 0 by default).
#include <vector>

#include "rhap/core/shapes.h"

namespace rhap::distance {

struct PersonModel {
  double radius_m = 0.3;  // cylinder radius of a person
  double height_m = 2.0;  // cylinder height, from base_z_m up
  double base_z_m = 0.0;  // floor height under the person
  template <class V>
  void visit(V& v) {
    v.field("radius_m", radius_m, "cylinder radius of a person");
    v.field("height_m", height_m, "cylinder height, from base_z_m up");
    v.field("base_z_m", base_z_m, "floor height under the person");
  }
};

struct CompositeParams {
  int num_steps = 20;              // n: predicted timesteps covered (paper: 20)
  double dt_s = 0.5;               // spacing of the predicted timesteps (paper: 0.5 s)
  double radius_growth_mps = 0.0;  // growth of the person radius per second of prediction time
  PersonModel person;              // the primitive composited at each predicted position
  // Materialised fields only: the min with a person's cylinder is taken within this distance of
  // it; the field is exact wherever it is <= truncation_m (choose >= ε + largest sphere radius).
  double truncation_m = 1.0;

  template <class V>
  void visit(V& v) {
    v.field("num_steps", num_steps, "predicted timesteps covered (paper: 20)");
    v.field("dt_s", dt_s, "spacing of the predicted timesteps (paper: 0.5 s)");
    v.field("radius_growth_mps", radius_growth_mps,
            "growth of the person radius per second of prediction time");
    v.group("person", person, "the cylinder composited at each predicted position");
    v.field("truncation_m", truncation_m, "materialised fields: exact where <= this");
  }

  // Throws rhap::Error naming the bad field.
  void validate() const;
};

struct PersonPrediction {
  std::vector<Vec2> positions_m;  // x, y in `map` at t0_s + k·dt_s; at least one
};

struct Predictions {
  double t0_s = 0.0;  // time of positions_m[0] (absolute clock)
  std::vector<PersonPrediction> people;

  // Throws rhap::Error when t0 is not finite, a person has no positions or a non-finite one.
  void validate() const;
};

// The cylinder of person j at absolute time t_s (see the file comment).
VerticalCylinder person_cylinder_at(const Predictions& predictions, size_t person,
                                    const CompositeParams& params, double t_s);

}  // namespace rhap::distance
