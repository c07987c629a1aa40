#pragma once
// The hinge loss of GPMP2's obstacle and limit costs: h(d) = ε − d for d < ε, else 0, with
// derivative −1 inside the band and 0 outside. Zero at and beyond the threshold.
namespace rhap::planning {

inline double hinge(double d, double eps, double* dh_dd = nullptr) {
  if (d < eps) {
    if (dh_dd) *dh_dd = -1.0;
    return eps - d;
  }
  if (dh_dd) *dh_dd = 0.0;
  return 0.0;
}

}  // namespace rhap::planning
