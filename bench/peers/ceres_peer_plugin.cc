// librhap_ceres_peer.so: the Ceres solve behind peers/ceres_peer.h, the only code that links Ceres
// outside the tests.
#include "peers/ceres_bridge.h"
#include "peers/ceres_peer.h"

extern "C" rhap::bench::CeresPeerResult rhap_ceres_peer_solve(
    const rhap::graph::FactorGraph& graph, const rhap::graph::Values& initial,
    const rhap::bench::CeresPeerSettings& s) {
  rhap::testing::CeresOptions co;
  co.linear_solver = s.sparse ? ceres::SPARSE_NORMAL_CHOLESKY : ceres::DENSE_QR;
  co.function_tolerance = s.function_tolerance;
  co.gradient_tolerance = s.gradient_tolerance;
  co.parameter_tolerance = s.parameter_tolerance;
  co.max_num_iterations = s.max_num_iterations;
  co.initial_trust_region_radius = s.initial_trust_region_radius;
  rhap::testing::CeresProblem problem(graph, initial);
  const ceres::Solver::Summary summary = problem.solve(co);
  return {summary.final_cost, static_cast<int>(summary.iterations.size()) - 1};
}
