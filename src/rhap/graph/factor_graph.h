#pragma once
// A nonlinear least-squares problem: cost(x) = ½ Σ_f ‖e_f(x)‖² over whitened factor residuals.
// Linearising at x gives the Gauss–Newton normal equations H δ = −g with H = Σ_f J_fᵀ J_f and
// g = Σ_f J_fᵀ e_f, where J_f = ∂e_f/∂x is non-zero only in the columns of the factor's keys.
#include <memory>
#include <string>
#include <vector>

#include "rhap/graph/factor.h"
#include "rhap/graph/values.h"

namespace rhap::graph {

class NormalEquations;

class FactorGraph {
 public:
  FactorGraph() = default;

  // Adds a factor; throws rhap::Error for a null pointer.
  void add(std::shared_ptr<const Factor> factor);
  int size() const { return static_cast<int>(factors_.size()); }
  bool empty() const { return factors_.empty(); }
  const Factor& factor(int i) const { return *factors_[i]; }
  const std::vector<std::shared_ptr<const Factor>>& factors() const { return factors_; }

  // ½ Σ ‖e_f‖² at `values` (NaN/inf propagate). Allocates scratch; the solvers use the
  // overload below.
  double cost(const Values& values) const;
  // Same, using the scratch of `ne` (set up for this graph and these variable sizes). When a
  // residual is not finite returns +inf and sets *bad_factor to its index (else −1).
  double cost(const Values& values, NormalEquations* ne, int* bad_factor) const;

  // Throws rhap::Error naming the factor (index and name) unless every factor has at least one
  // key, distinct keys in [0, values.size()), dim() ≥ 1, and its evaluate() at `values` returns
  // a residual of length dim() and one dim() × size(x_k) Jacobian per key.
  void validate(const Values& values) const;

  // Largest key distance within one factor (0 for unary-only graphs): the block bandwidth of H.
  int bandwidth() const;

  // Fills ne's H, g and cost at `values`; ne must have been set up with ne->setup(*this, values)
  // (or an identical structure). Returns −1, or the index of the first factor whose residual or
  // Jacobian is not finite (ne is then incomplete). Throws rhap::Error when a factor returns
  // a residual or Jacobian of the wrong size.
  int linearize(const Values& values, NormalEquations* ne) const;

  // Evaluate once, assemble later (what the LM loop does): evaluate_trial() evaluates every
  // factor with its Jacobians at `values` into ne's trial buffers and returns ½ Σ ‖e_f‖²
  // (+inf, with *bad_factor set, when a residual is not finite, like cost()). accept_trial()
  // makes those buffers current, and linearize_stored() fills H, g and cost from the current
  // buffers exactly as linearize() would at those values, without re-evaluating any factor.
  // linearize_stored() returns −1 or the index of the first factor whose residual or Jacobian
  // is not finite; it needs a preceding linearize() or accept_trial().
  double evaluate_trial(const Values& values, NormalEquations* ne, int* bad_factor) const;
  void accept_trial(NormalEquations* ne) const;
  int linearize_stored(const Values& values, NormalEquations* ne) const;

  // "factor #i 'name' (keys a, b)": how messages refer to factor i.
  std::string describe(int i) const;
  // The same with the factor's current error at `values`: "… cost ½‖e‖² = c, max |e_j| = m".
  std::string describe(int i, const Values& values) const;
  // Every factor, one line each, most costly first (for debugging a graph that will not solve).
  std::string report(const Values& values) const;

 private:
  // Residuals (and Jacobians when J is given) of every factor into (*e)[i], (*J)[i]; returns the
  // cost, or +inf with *bad_factor set at the first non-finite residual.
  double evaluate_all(const Values& values, NormalEquations* ne, std::vector<VecX>* e,
                      std::vector<std::vector<MatX>>* J, int* bad_factor) const;
  std::vector<std::shared_ptr<const Factor>> factors_;
};

// H and g stored by dense blocks: block (i, j), i ≥ j, exists when some factor touches both
// variables i and j; every diagonal block exists. Also holds the per-factor residual and Jacobian
// scratch, so re-linearising allocates nothing.
class NormalEquations {
 public:
  struct BlockEntry {
    int row;  // variable i
    int col;  // variable j ≤ i
  };

  // Builds the block pattern for `graph` over variables shaped like `values`. Allocates only when
  // the pattern changes. Throws rhap::Error naming the factor for empty, repeated or out-of-range
  // keys, or dim() < 1.
  void setup(const FactorGraph& graph, const Values& values);

  int num_vars() const { return static_cast<int>(var_dims_.size()); }
  int var_dim(int k) const { return var_dims_[k]; }
  int var_offset(int k) const { return var_offsets_[k]; }
  const std::vector<int>& var_dims() const { return var_dims_; }
  int dim() const { return var_offsets_.empty() ? 0 : var_offsets_.back(); }
  // Largest |i − j| over the stored blocks.
  int bandwidth() const { return bandwidth_; }

  int num_blocks() const { return static_cast<int>(entries_.size()); }
  const BlockEntry& entry(int slot) const { return entries_[slot]; }
  // Block (entry(slot).row, entry(slot).col) of H; of a diagonal block only the lower triangle
  // is filled (the strict upper triangle stays 0).
  const MatX& block(int slot) const { return blocks_[slot]; }
  int diagonal_slot(int k) const { return diag_slots_[k]; }
  // g = Σ Jᵀe (length dim()).
  const VecX& gradient() const { return g_; }
  // ½ Σ ‖e‖² at the linearisation point.
  double cost() const { return cost_; }
  // Number of stored scalars of the lower block triangle (structural non-zeros of tril(H)).
  long structural_nonzeros() const { return nnz_lower_; }

  // Dense H (tests and small problems).
  MatX hessian_dense() const;

 private:
  friend class FactorGraph;

  std::vector<int> var_dims_;
  std::vector<int> var_offsets_;
  int bandwidth_ = 0;
  std::vector<BlockEntry> entries_;
  std::vector<MatX> blocks_;
  std::vector<int> diag_slots_;
  long nnz_lower_ = 0;
  VecX g_;
  double cost_ = 0.0;
  // Per factor f: slot of block (key_a, key_b) at a·m + b when key_a ≥ key_b, else −1.
  std::vector<std::vector<int>> factor_slots_;
  std::vector<VecX> e_;
  std::vector<std::vector<MatX>> J_;
  std::vector<VecX> trial_e_;  // evaluate_trial() output (swapped in on accept)
  std::vector<std::vector<MatX>> trial_J_;
  std::vector<const VecX*> x_;
  // A non-zero entry of one Jacobian row: ∂e_r/∂x[key_index][col] = value (assembly scratch).
  struct RowEntry {
    int key_index;
    int col;
    double value;
  };
  std::vector<RowEntry> row_nz_;
  // A column of one factor's Jacobian with a non-zero entry (assembly scratch).
  struct ColumnRef {
    int key_index;
    int col;
    const double* data;
  };
  std::vector<ColumnRef> col_nz_;
};

}  // namespace rhap::graph
