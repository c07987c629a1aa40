#pragma once
// The variables of a problem: variable k is a vector of fixed size (support state k of a
// trajectory is [q_k; q̇_k]). Keys are dense indices 0 … size−1.
#include <vector>

#include "rhap/core/types.h"

namespace rhap::graph {

class Values {
 public:
  Values() = default;
  explicit Values(std::vector<VecX> vars) : vars_(std::move(vars)) {}

  int size() const { return static_cast<int>(vars_.size()); }
  const VecX& at(int k) const { return vars_[k]; }
  VecX& at(int k) { return vars_[k]; }
  void push_back(VecX v) { vars_.push_back(std::move(v)); }
  // Total number of scalar unknowns.
  int total_dim() const {
    int n = 0;
    for (const VecX& v : vars_) n += static_cast<int>(v.size());
    return n;
  }
  const std::vector<VecX>& vars() const { return vars_; }

 private:
  std::vector<VecX> vars_;
};

}  // namespace rhap::graph
