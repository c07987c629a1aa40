#pragma once
// A factor of a nonlinear least-squares problem: a whitened residual e(x_k1, …, x_km) over a few
// variables, with its Jacobians. The problem minimises cost = ½ Σ_f ‖e_f‖² (GTSAM's convention;
// e is already multiplied by the square root of the information, see noise.h). Variables are
// plain vectors updated additively (x ← x + δ); Jacobians are with respect to those coordinates.
#include <string>
#include <vector>

#include "rhap/core/types.h"

namespace rhap::graph {

class Factor {
 public:
  Factor(std::vector<int> keys, int residual_dim) : keys_(std::move(keys)), dim_(residual_dim) {}
  virtual ~Factor() = default;

  // Indices of the variables this factor touches, in the order evaluate() receives them.
  const std::vector<int>& keys() const { return keys_; }
  // Length of the whitened residual.
  int dim() const { return dim_; }

  // Whitened residual *e (resized to dim()) at the variables x[0..m) (x[j] is variable keys()[j]);
  // when J is given, (*J)[j] receives ∂e/∂x[j] (dim() × size of x[j]). J is resized by the caller
  // to keys().size() entries.
  virtual void evaluate(const std::vector<const VecX*>& x, VecX* e, std::vector<MatX>* J) const = 0;

  // A short name for reports and test messages ("gp_prior", "obstacle", ...).
  virtual std::string name() const = 0;

 private:
  std::vector<int> keys_;
  int dim_;
};

}  // namespace rhap::graph
