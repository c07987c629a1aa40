#pragma once
// Eigen aliases used across rhap. Positions are in metres in the `map` frame (REP-103).
#include <Eigen/Core>
#include <cstdint>

namespace rhap {

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;
template <int D>
using Veci = Eigen::Matrix<int64_t, D, 1>;

using Vec2 = Vec<2>;
using Vec3 = Vec<3>;
using Vec2i = Veci<2>;
using Vec3i = Veci<3>;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;

}  // namespace rhap
