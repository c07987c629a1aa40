#include "rhap/graph/factor_graph.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <utility>

#include "rhap/core/error.h"

namespace rhap::graph {
namespace {

// Throws unless factor i has a usable key list over n variables (messages built only on failure).
void check_keys(const FactorGraph& graph, int i, int n) {
  const Factor& f = graph.factor(i);
  const std::vector<int>& keys = f.keys();
  const auto fail = [&](const std::string& what) {
    throw Error("FactorGraph: " + graph.describe(i) + ": " + what);
  };
  if (keys.empty()) fail("has no keys");
  if (f.dim() < 1) fail("residual dimension must be >= 1, got " + std::to_string(f.dim()));
  for (size_t a = 0; a < keys.size(); ++a) {
    if (keys[a] < 0 || keys[a] >= n) {
      fail("key " + std::to_string(keys[a]) + " is out of range [0, " + std::to_string(n) + ")");
    }
    for (size_t b = 0; b < a; ++b) {
      if (keys[a] == keys[b]) fail("key " + std::to_string(keys[a]) + " appears twice");
    }
  }
}

void check_sizes(const FactorGraph& graph, int i, const Values& values, const VecX& e,
                 const std::vector<MatX>* J) {
  // Conditions first: the messages are only built on failure (this runs in the solver loop).
  const Factor& f = graph.factor(i);
  if (e.size() != f.dim()) {
    throw Error("FactorGraph: " + graph.describe(i) + ": residual has length " +
                std::to_string(e.size()) + ", dim() is " + std::to_string(f.dim()));
  }
  if (J == nullptr) return;
  if (J->size() != f.keys().size()) {
    throw Error("FactorGraph: " + graph.describe(i) + ": wrong number of Jacobians");
  }
  for (size_t a = 0; a < J->size(); ++a) {
    const MatX& Ja = (*J)[a];
    const int k = f.keys()[a];
    if (Ja.rows() != f.dim() || Ja.cols() != values.at(k).size()) {
      throw Error("FactorGraph: " + graph.describe(i) + ": Jacobian wrt key " + std::to_string(k) +
                  " is " + std::to_string(Ja.rows()) + "x" + std::to_string(Ja.cols()) +
                  ", expected " + std::to_string(f.dim()) + "x" +
                  std::to_string(values.at(k).size()));
    }
  }
}

// Indices of the columns of J that are not identically zero (obstacle factors do not depend on
// velocities, hinge rows vanish away from obstacles, ...): the products below skip the rest.
void nonzero_columns(const MatX& J, std::vector<int>* cols) {
  cols->clear();
  for (int c = 0; c < J.cols(); ++c) {
    if (J.col(c).squaredNorm() != 0.0) cols->push_back(c);
  }
}

// H_ab += J_aᵀ J_b as dot products of non-zero columns (contiguous, no temporaries or GEMM
// set-up, which dominate at these sizes); only the lower triangle when a is b (a diagonal block).
void add_jtj(const MatX& Ja, const std::vector<int>& ca, const MatX& Jb, const std::vector<int>& cb,
             bool diagonal, MatX* H) {
  for (int c : cb) {
    const auto jc = Jb.col(c);
    for (int r : ca) {
      if (diagonal && r < c) continue;
      (*H)(r, c) += Ja.col(r).dot(jc);
    }
  }
}

// True when e and every J are finite: a NaN or inf anywhere makes the sum of squares non-finite
// (so does an entry beyond ~1e154, which is as unusable). Vectorised, unlike allFinite().
bool all_finite(const VecX& e, const std::vector<MatX>& J) {
  double s = e.squaredNorm();
  for (const MatX& Ja : J) s += Ja.squaredNorm();
  return std::isfinite(s);
}

}  // namespace

void FactorGraph::add(std::shared_ptr<const Factor> factor) {
  check(factor != nullptr, "FactorGraph::add", "factor is null");
  factors_.push_back(std::move(factor));
}

std::string FactorGraph::describe(int i) const {
  std::string s = "factor #" + std::to_string(i) + " '" + factors_[i]->name() + "' (keys";
  const std::vector<int>& keys = factors_[i]->keys();
  for (size_t a = 0; a < keys.size(); ++a) s += (a ? ", " : " ") + std::to_string(keys[a]);
  return s + ")";
}

int FactorGraph::bandwidth() const {
  int b = 0;
  for (const auto& f : factors_) {
    if (f->keys().empty()) continue;
    const auto [lo, hi] = std::minmax_element(f->keys().begin(), f->keys().end());
    b = std::max(b, *hi - *lo);
  }
  return b;
}

double FactorGraph::cost(const Values& values) const {
  double c = 0.0;
  std::vector<const VecX*> x;
  VecX e;
  for (const auto& f : factors_) {
    x.clear();
    for (int k : f->keys()) x.push_back(&values.at(k));
    f->evaluate(x, &e, nullptr);
    c += 0.5 * e.squaredNorm();
  }
  return c;
}

double FactorGraph::cost(const Values& values, NormalEquations* ne, int* bad_factor) const {
  assert(ne->e_.size() == factors_.size() && "NormalEquations::setup() first");
  *bad_factor = -1;
  double c = 0.0;
  for (int i = 0; i < size(); ++i) {
    const Factor& f = *factors_[i];
    ne->x_.clear();
    for (int k : f.keys()) ne->x_.push_back(&values.at(k));
    VecX& e = ne->e_[i];
    f.evaluate(ne->x_, &e, nullptr);
    if (e.size() != f.dim()) check_sizes(*this, i, values, e, nullptr);
    const double ci = 0.5 * e.squaredNorm();
    if (!std::isfinite(ci)) {
      *bad_factor = i;
      return std::numeric_limits<double>::infinity();
    }
    c += ci;
  }
  return c;
}

void FactorGraph::validate(const Values& values) const {
  std::vector<const VecX*> x;
  VecX e;
  std::vector<MatX> J;
  for (int i = 0; i < size(); ++i) {
    check_keys(*this, i, values.size());
    const Factor& f = *factors_[i];
    x.clear();
    for (int k : f.keys()) x.push_back(&values.at(k));
    J.assign(f.keys().size(), MatX());
    f.evaluate(x, &e, &J);
    check_sizes(*this, i, values, e, &J);
  }
}

int FactorGraph::linearize(const Values& values, NormalEquations* ne) const {
  for (int i = 0; i < size(); ++i) {
    const Factor& f = *factors_[i];
    ne->x_.clear();
    for (int k : f.keys()) ne->x_.push_back(&values.at(k));
    f.evaluate(ne->x_, &ne->e_[i], &ne->J_[i]);
  }
  return linearize_stored(values, ne);
}

double FactorGraph::evaluate_trial(const Values& values, NormalEquations* ne,
                                   int* bad_factor) const {
  assert(ne->trial_e_.size() == factors_.size() && "NormalEquations::setup() first");
  *bad_factor = -1;
  double c = 0.0;
  for (int i = 0; i < size(); ++i) {
    const Factor& f = *factors_[i];
    ne->x_.clear();
    for (int k : f.keys()) ne->x_.push_back(&values.at(k));
    VecX& e = ne->trial_e_[i];
    f.evaluate(ne->x_, &e, &ne->trial_J_[i]);
    if (e.size() != f.dim()) check_sizes(*this, i, values, e, nullptr);
    const double ci = 0.5 * e.squaredNorm();
    if (!std::isfinite(ci)) {
      *bad_factor = i;
      return std::numeric_limits<double>::infinity();
    }
    c += ci;
  }
  return c;
}

void FactorGraph::accept_trial(NormalEquations* ne) const {
  ne->e_.swap(ne->trial_e_);
  ne->J_.swap(ne->trial_J_);
}

int FactorGraph::linearize_stored(const Values& values, NormalEquations* ne) const {
  for (MatX& B : ne->blocks_) B.setZero();
  ne->g_.setZero();
  ne->cost_ = 0.0;
  for (int i = 0; i < size(); ++i) {
    const Factor& f = *factors_[i];
    const std::vector<int>& keys = f.keys();
    const int m = static_cast<int>(keys.size());
    VecX& e = ne->e_[i];
    std::vector<MatX>& J = ne->J_[i];
    check_sizes(*this, i, values, e, &J);
    if (!all_finite(e, J)) return i;
    ne->cost_ += 0.5 * e.squaredNorm();
    // Rows that contribute: a row with zero residual and zero Jacobian adds nothing to H or g,
    // and hinge factors (obstacles, limits) are inactive on most rows, so those are dropped first.
    std::vector<int>& rows = ne->rows_;
    rows.clear();
    for (int r = 0; r < e.size(); ++r) {
      bool nz = e[r] != 0.0;
      for (int a = 0; a < m && !nz; ++a) nz = J[a].row(r).squaredNorm() != 0.0;
      if (nz) rows.push_back(r);
    }
    if (rows.empty()) continue;
    const std::vector<MatX>* Jr = &J;
    const VecX* er = &e;
    if (rows.size() < static_cast<size_t>(e.size())) {
      const int nr = static_cast<int>(rows.size());
      if (ne->Jc_.size() < static_cast<size_t>(m)) ne->Jc_.resize(m);
      for (int a = 0; a < m; ++a) {
        ne->Jc_[a].resize(nr, J[a].cols());
        for (int r = 0; r < nr; ++r) ne->Jc_[a].row(r) = J[a].row(rows[r]);
      }
      ne->ec_.resize(nr);
      for (int r = 0; r < nr; ++r) ne->ec_[r] = e[rows[r]];
      Jr = &ne->Jc_;
      er = &ne->ec_;
    }
    const std::vector<int>& slots = ne->factor_slots_[i];
    if (ne->nz_cols_.size() < static_cast<size_t>(m)) ne->nz_cols_.resize(m);
    for (int a = 0; a < m; ++a) nonzero_columns((*Jr)[a], &ne->nz_cols_[a]);
    for (int a = 0; a < m; ++a) {
      const int ka = keys[a];
      double* g = ne->g_.data() + ne->var_offsets_[ka];
      for (int c : ne->nz_cols_[a]) g[c] += (*Jr)[a].col(c).dot(*er);
      for (int b = 0; b < m; ++b) {
        const int s = slots[a * m + b];
        if (s >= 0) {
          add_jtj((*Jr)[a], ne->nz_cols_[a], (*Jr)[b], ne->nz_cols_[b], a == b, &ne->blocks_[s]);
        }
      }
    }
  }
  return -1;
}

void NormalEquations::setup(const FactorGraph& graph, const Values& values) {
  const int n = values.size();
  std::vector<int> dims(n);
  for (int k = 0; k < n; ++k) dims[k] = static_cast<int>(values.at(k).size());

  // Block pattern: every diagonal block, plus (max, min) of each key pair of each factor.
  std::vector<std::pair<int, int>> pairs;
  pairs.reserve(n + 4 * graph.size());
  for (int k = 0; k < n; ++k) pairs.emplace_back(k, k);
  for (int i = 0; i < graph.size(); ++i) {
    check_keys(graph, i, n);
    const std::vector<int>& keys = graph.factor(i).keys();
    for (int ka : keys) {
      for (int kb : keys) {
        if (ka > kb) pairs.emplace_back(ka, kb);
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());

  bool same = dims == var_dims_ && pairs.size() == entries_.size();
  for (size_t s = 0; same && s < pairs.size(); ++s) {
    same = entries_[s].row == pairs[s].first && entries_[s].col == pairs[s].second;
  }
  if (!same) {
    var_dims_ = dims;
    var_offsets_.assign(n + 1, 0);
    for (int k = 0; k < n; ++k) var_offsets_[k + 1] = var_offsets_[k] + dims[k];
    entries_.resize(pairs.size());
    blocks_.resize(pairs.size());
    diag_slots_.assign(n, -1);
    bandwidth_ = 0;
    nnz_lower_ = 0;
    for (size_t s = 0; s < pairs.size(); ++s) {
      const auto [r, c] = pairs[s];
      entries_[s] = {r, c};
      blocks_[s].setZero(dims[r], dims[c]);
      if (r == c) {
        diag_slots_[r] = static_cast<int>(s);
        nnz_lower_ += static_cast<long>(dims[r]) * (dims[r] + 1) / 2;
      } else {
        nnz_lower_ += static_cast<long>(dims[r]) * dims[c];
      }
      bandwidth_ = std::max(bandwidth_, r - c);
    }
    g_.setZero(dim());
  }

  // Per-factor slots and scratch (cheap; redone every time because the factors may differ).
  factor_slots_.resize(graph.size());
  e_.resize(graph.size());
  J_.resize(graph.size());
  trial_e_.resize(graph.size());
  trial_J_.resize(graph.size());
  for (int i = 0; i < graph.size(); ++i) {
    const std::vector<int>& keys = graph.factor(i).keys();
    const int m = static_cast<int>(keys.size());
    std::vector<int>& slots = factor_slots_[i];
    slots.assign(static_cast<size_t>(m) * m, -1);
    for (int a = 0; a < m; ++a) {
      for (int b = 0; b < m; ++b) {
        if (keys[a] < keys[b]) continue;
        const auto it =
            std::lower_bound(pairs.begin(), pairs.end(), std::make_pair(keys[a], keys[b]));
        slots[a * m + b] = static_cast<int>(it - pairs.begin());
      }
    }
    J_[i].resize(m);
    trial_J_[i].resize(m);
  }
}

MatX NormalEquations::hessian_dense() const {
  MatX H = MatX::Zero(dim(), dim());
  for (int s = 0; s < num_blocks(); ++s) {
    const auto [r, c] = entries_[s];
    if (r == c) {
      H.block(var_offsets_[r], var_offsets_[r], var_dims_[r], var_dims_[r]) =
          blocks_[s].selfadjointView<Eigen::Lower>();
    } else {
      H.block(var_offsets_[r], var_offsets_[c], var_dims_[r], var_dims_[c]) = blocks_[s];
      H.block(var_offsets_[c], var_offsets_[r], var_dims_[c], var_dims_[r]) =
          blocks_[s].transpose();
    }
  }
  return H;
}

}  // namespace rhap::graph
