#pragma once
// The Ceres peer of `rhap bench plan` as a plugin, librhap_ceres_peer.so, opened with dlopen on
// first use: the CLI does not load Ceres and the dozen libraries behind it for every command.
// Built when CMake finds Ceres, next to the rhap binary (and installed to LIBDIR/rhap/); without it
// the bench prints no Ceres rows.
#include <cmath>
#include <string>

#include "rhap/graph/factor_graph.h"
#include "rhap/graph/values.h"

namespace rhap::bench {

struct CeresPeerSettings {
  bool sparse = true;  // SPARSE_NORMAL_CHOLESKY (false: DENSE_QR)
  double function_tolerance = 1e-14;
  double gradient_tolerance = 1e-14;
  double parameter_tolerance = 1e-14;
  int max_num_iterations = 1000;
  double initial_trust_region_radius = 1e4;  // Ceres' default (= 1/λ₀)
};

struct CeresPeerResult {
  double final_cost = NAN;
  int iterations = -1;  // Ceres' iterations, the initial evaluation not counted
};

// Builds the ceres::Problem of `graph` from `initial` and solves it.
using CeresPeerSolve = CeresPeerResult (*)(const graph::FactorGraph& graph,
                                           const graph::Values& initial,
                                           const CeresPeerSettings& settings);

// The plugin's solve function (opened once), or null with the reason in *why.
CeresPeerSolve ceres_peer(std::string* why = nullptr);

}  // namespace rhap::bench
