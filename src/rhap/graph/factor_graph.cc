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

// Factors with at most this many keys assemble without heap scratch.
constexpr int kMaxFastKeys = 4;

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

std::string FactorGraph::describe(int i, const Values& values) const {
  const Factor& f = *factors_[i];
  std::vector<const VecX*> x;
  for (int k : f.keys()) x.push_back(&values.at(k));
  VecX e;
  f.evaluate(x, &e, nullptr);
  return describe(i) + ": cost " + format_number(0.5 * e.squaredNorm()) + ", max |e_j| " +
         format_number(e.size() ? e.cwiseAbs().maxCoeff() : 0.0);
}

std::string FactorGraph::report(const Values& values) const {
  std::vector<std::pair<double, int>> order;
  for (int i = 0; i < size(); ++i) {
    const Factor& f = *factors_[i];
    std::vector<const VecX*> x;
    for (int k : f.keys()) x.push_back(&values.at(k));
    VecX e;
    f.evaluate(x, &e, nullptr);
    order.push_back({-0.5 * e.squaredNorm(), i});
  }
  std::sort(order.begin(), order.end());
  std::string out;
  for (const auto& [cost, i] : order) out += describe(i, values) + "\n";
  return out;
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
  return evaluate_all(values, ne, &ne->e_, nullptr, bad_factor);
}

double FactorGraph::evaluate_all(const Values& values, NormalEquations* ne, std::vector<VecX>* e,
                                 std::vector<std::vector<MatX>>* J, int* bad_factor) const {
  *bad_factor = -1;
  double c = 0.0;
  for (int i = 0; i < size(); ++i) {
    const Factor& f = *factors_[i];
    ne->x_.clear();
    for (int k : f.keys()) ne->x_.push_back(&values.at(k));
    VecX& ei = (*e)[i];
    f.evaluate(ne->x_, &ei, J ? &(*J)[i] : nullptr);
    if (ei.size() != f.dim()) check_sizes(*this, i, values, ei, nullptr);
    const double ci = 0.5 * ei.squaredNorm();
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
  return evaluate_all(values, ne, &ne->trial_e_, &ne->trial_J_, bad_factor);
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
    // Row by row, over the non-zero entries of the row only: H += j_rᵀj_r, g += j_rᵀe_r. GP-prior
    // rows hold a few non-zeros of their 4·dof columns, obstacle rows only q columns, and hinge
    // rows (obstacles, limits) are all zero when inactive, so this is far cheaper than dense
    // JᵀJ. Entries are visited in ascending key order, so each pair lands in the lower triangle.
    int order[kMaxFastKeys];
    double* block[kMaxFastKeys * kMaxFastKeys];
    int ld[kMaxFastKeys * kMaxFastKeys];
    const std::vector<int>& slots = ne->factor_slots_[i];
    std::vector<int> order_big;
    std::vector<double*> block_big;
    std::vector<int> ld_big;
    int* ord = order;
    double** blk = block;
    int* lds = ld;
    if (m > kMaxFastKeys) {
      order_big.resize(m);
      block_big.resize(static_cast<size_t>(m) * m);
      ld_big.resize(static_cast<size_t>(m) * m);
      ord = order_big.data();
      blk = block_big.data();
      lds = ld_big.data();
    }
    for (int a = 0; a < m; ++a) ord[a] = a;
    std::sort(ord, ord + m, [&](int x, int y) { return keys[x] < keys[y]; });
    for (int a = 0; a < m; ++a) {
      for (int b = 0; b < m; ++b) {
        const int sl = slots[a * m + b];
        blk[a * m + b] = sl >= 0 ? ne->blocks_[sl].data() : nullptr;
        lds[a * m + b] = sl >= 0 ? static_cast<int>(ne->blocks_[sl].rows()) : 0;
      }
    }
    // The columns holding a non-zero (a vectorised norm per column, in ascending key order): the
    // row loop reads only those, so all-zero columns (obstacle factors' q̇ columns, spheres out of
    // the band) and all-zero factors (inactive limit hinges) cost one pass over contiguous memory.
    // Row entries are gathered without branches (each is written, the count advances past
    // non-zeros): zero patterns defeat branch prediction.
    std::vector<NormalEquations::ColumnRef>& cols_nz = ne->col_nz_;
    cols_nz.clear();
    for (int oa = 0; oa < m; ++oa) {
      const int a = ord[oa];
      const MatX& Ja = J[a];
      for (int c = 0; c < Ja.cols(); ++c) {
        if (Ja.col(c).squaredNorm() != 0.0) {
          cols_nz.push_back({a, c, Ja.data() + static_cast<long>(c) * Ja.rows()});
        }
      }
    }
    if (cols_nz.empty()) continue;
    const int n_cols = static_cast<int>(cols_nz.size());
    std::vector<NormalEquations::RowEntry>& nz = ne->row_nz_;
    if (static_cast<int>(nz.size()) < n_cols) nz.resize(n_cols);
    for (int r = 0; r < e.size(); ++r) {
      int n_nz = 0;
      for (int k = 0; k < n_cols; ++k) {
        const NormalEquations::ColumnRef& C = cols_nz[k];
        const double v = C.data[r];
        nz[n_nz] = {C.key_index, C.col, v};
        n_nz += v != 0.0;
      }
      if (n_nz == 0) continue;
      const double er = e[r];
      for (int p = 0; p < n_nz; ++p) {
        const NormalEquations::RowEntry P = nz[p];
        ne->g_[ne->var_offsets_[keys[P.key_index]] + P.col] += P.value * er;
        const int row_base = P.key_index * m;
        for (int q = 0; q <= p; ++q) {
          const NormalEquations::RowEntry& Q = nz[q];
          const int bi = row_base + Q.key_index;
          blk[bi][P.col + static_cast<long>(Q.col) * lds[bi]] += P.value * Q.value;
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
