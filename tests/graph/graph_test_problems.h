#pragma once
// Small factors and problems for the graph tests (not part of the library).
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "rhap/core/rng.h"
#include "rhap/graph/factor.h"
#include "rhap/graph/factor_graph.h"
#include "rhap/graph/noise.h"
#include "rhap/graph/values.h"

namespace rhap::graph::test {

// e = R (x − z).
class PriorFactor : public Factor {
 public:
  PriorFactor(int key, VecX z, GaussianNoise noise)
      : Factor({key}, static_cast<int>(z.size())), z_(std::move(z)), noise_(std::move(noise)) {}
  void evaluate(const std::vector<const VecX*>& x, VecX* e, std::vector<MatX>* J) const override {
    *e = *x[0] - z_;
    noise_.whiten_in_place(e);
    if (J) (*J)[0] = noise_.sqrt_information();
  }
  std::string name() const override { return "prior"; }

 private:
  VecX z_;
  GaussianNoise noise_;
};

// e = R (x_j − x_i − z).
class BetweenFactor : public Factor {
 public:
  BetweenFactor(int i, int j, VecX z, GaussianNoise noise)
      : Factor({i, j}, static_cast<int>(z.size())), z_(std::move(z)), noise_(std::move(noise)) {}
  void evaluate(const std::vector<const VecX*>& x, VecX* e, std::vector<MatX>* J) const override {
    *e = *x[1] - *x[0] - z_;
    noise_.whiten_in_place(e);
    if (J) {
      (*J)[0] = -noise_.sqrt_information();
      (*J)[1] = noise_.sqrt_information();
    }
  }
  std::string name() const override { return "between"; }

 private:
  VecX z_;
  GaussianNoise noise_;
};

// e = (‖p_i − p_j‖ − r) / σ for 2-D points.
class RangeFactor : public Factor {
 public:
  RangeFactor(int i, int j, double range_m, double sigma_m)
      : Factor({i, j}, 1), range_m_(range_m), sigma_m_(sigma_m) {}
  void evaluate(const std::vector<const VecX*>& x, VecX* e, std::vector<MatX>* J) const override {
    const Vec2 d = x[0]->head<2>() - x[1]->head<2>();
    const double n = d.norm();
    e->resize(1);
    (*e)[0] = (n - range_m_) / sigma_m_;
    if (J) {
      const Vec2 u = d / n / sigma_m_;
      (*J)[0] = u.transpose();
      (*J)[1] = -u.transpose();
    }
  }
  std::string name() const override { return "range"; }

 private:
  double range_m_, sigma_m_;
};

// Curve fitting: variable (m, c), e = (y − exp(m·t + c)) / σ.
class ExpCurveFactor : public Factor {
 public:
  ExpCurveFactor(int key, double t, double y, double sigma)
      : Factor({key}, 1), t_(t), y_(y), sigma_(sigma) {}
  void evaluate(const std::vector<const VecX*>& x, VecX* e, std::vector<MatX>* J) const override {
    const double m = (*x[0])[0], c = (*x[0])[1];
    const double f = std::exp(m * t_ + c);
    e->resize(1);
    (*e)[0] = (y_ - f) / sigma_;
    if (J) {
      (*J)[0].resize(1, 2);
      (*J)[0] << -f * t_ / sigma_, -f / sigma_;
    }
  }
  std::string name() const override { return "exp_curve"; }

 private:
  double t_, y_, sigma_;
};

// Constant-velocity GP prior between [q_i; q̇_i] and [q_j; q̇_j] (d = dim q):
// e = R (Φ x_i − x_j), Φ = [[I, Δt I], [0, I]], Σ = Q(Δt) = [[Δt³/3, Δt²/2], [Δt²/2, Δt]] ⊗ Qc.
class GpPriorFactor : public Factor {
 public:
  GpPriorFactor(int i, int j, int d, double dt_s, double qc)
      : Factor({i, j}, 2 * d), d_(d), dt_s_(dt_s), noise_(make_noise(d, dt_s, qc)) {}
  void evaluate(const std::vector<const VecX*>& x, VecX* e, std::vector<MatX>* J) const override {
    const VecX& a = *x[0];
    const VecX& b = *x[1];
    e->resize(2 * d_);
    e->head(d_) = a.head(d_) + dt_s_ * a.tail(d_) - b.head(d_);
    e->tail(d_) = a.tail(d_) - b.tail(d_);
    noise_.whiten_in_place(e);
    if (J) {
      MatX Phi = MatX::Identity(2 * d_, 2 * d_);
      Phi.topRightCorner(d_, d_) = dt_s_ * MatX::Identity(d_, d_);
      (*J)[0] = noise_.whiten(Phi);
      (*J)[1] = -noise_.sqrt_information();
    }
  }
  std::string name() const override { return "gp_prior"; }

 private:
  static GaussianNoise make_noise(int d, double dt, double qc) {
    MatX Q(2 * d, 2 * d);
    const MatX I = MatX::Identity(d, d) * qc;
    Q << dt * dt * dt / 3 * I, dt * dt / 2 * I, dt * dt / 2 * I, dt * I;
    return GaussianNoise::covariance(Q);
  }
  int d_;
  double dt_s_;
  GaussianNoise noise_;
};

// Smooth repulsion of q (first d coordinates) from a centre: e = (a/σ)·exp(−‖q − c‖²/(2ρ²)).
class BumpFactor : public Factor {
 public:
  BumpFactor(int key, VecX centre, double amplitude, double rho, double sigma)
      : Factor({key}, 1), c_(std::move(centre)), a_(amplitude), rho_(rho), sigma_(sigma) {}
  void evaluate(const std::vector<const VecX*>& x, VecX* e, std::vector<MatX>* J) const override {
    const int d = static_cast<int>(c_.size());
    const VecX r = x[0]->head(d) - c_;
    const double v = a_ / sigma_ * std::exp(-r.squaredNorm() / (2 * rho_ * rho_));
    e->resize(1);
    (*e)[0] = v;
    if (J) {
      (*J)[0] = MatX::Zero(1, x[0]->size());
      (*J)[0].leftCols(d) = -v / (rho_ * rho_) * r.transpose();
    }
  }
  std::string name() const override { return "bump"; }

 private:
  VecX c_;
  double a_, rho_, sigma_;
};

// e = atan(x − z): Gauss–Newton overshoots (and raises the cost) from |x − z| ≳ 1.39.
class AtanFactor : public Factor {
 public:
  explicit AtanFactor(int key, double z = 0.0, bool wrong_sign = false)
      : Factor({key}, 1), z_(z), wrong_sign_(wrong_sign) {}
  void evaluate(const std::vector<const VecX*>& x, VecX* e, std::vector<MatX>* J) const override {
    const double u = (*x[0])[0] - z_;
    e->resize(1);
    (*e)[0] = std::atan(u);
    if (J) {
      (*J)[0].resize(1, 1);
      (*J)[0](0, 0) = (wrong_sign_ ? -1.0 : 1.0) / (1 + u * u);
    }
  }
  std::string name() const override { return wrong_sign_ ? "atan_wrong_jacobian" : "atan"; }

 private:
  double z_;
  bool wrong_sign_;
};

// e = sqrt(limit − x): NaN beyond the limit.
class SqrtLimitFactor : public Factor {
 public:
  SqrtLimitFactor(int key, double limit) : Factor({key}, 1), limit_(limit) {}
  void evaluate(const std::vector<const VecX*>& x, VecX* e, std::vector<MatX>* J) const override {
    const double s = std::sqrt(limit_ - (*x[0])[0]);
    e->resize(1);
    (*e)[0] = 0.1 * s;
    if (J) {
      (*J)[0].resize(1, 1);
      (*J)[0](0, 0) = -0.05 / s;
    }
  }
  std::string name() const override { return "sqrt_limit"; }

 private:
  double limit_;
};

// Returns a residual of the wrong length (or Jacobian of the wrong shape).
class BadShapeFactor : public Factor {
 public:
  BadShapeFactor(int key, bool bad_jacobian) : Factor({key}, 2), bad_jacobian_(bad_jacobian) {}
  void evaluate(const std::vector<const VecX*>& x, VecX* e, std::vector<MatX>* J) const override {
    *e = bad_jacobian_ ? VecX::Zero(2) : VecX::Zero(3);
    if (J) (*J)[0] = MatX::Zero(2, bad_jacobian_ ? x[0]->size() + 1 : x[0]->size());
  }
  std::string name() const override { return "bad_shape"; }

 private:
  bool bad_jacobian_;
};

struct Problem {
  FactorGraph graph;
  Values initial;
};

// n 2-D points on a noisy arc: anchor prior on p_0, weak priors on all, ranges to i+1 and i+2.
inline Problem range_chain(int n, uint64_t seed) {
  Rng rng(seed);
  Problem p;
  std::vector<Vec2> truth;
  for (int i = 0; i < n; ++i) {
    const double a = 0.3 * i;
    truth.emplace_back(3.0 * std::cos(a), 3.0 * std::sin(a));
  }
  for (int i = 0; i < n; ++i) {
    VecX guess = truth[i] + Vec2(rng.normal(0, 0.3), rng.normal(0, 0.3));
    p.initial.push_back(guess);
    VecX z = truth[i] + Vec2(rng.normal(0, 0.5), rng.normal(0, 0.5));
    p.graph.add(
        std::make_shared<PriorFactor>(i, z, GaussianNoise::isotropic(2, i == 0 ? 0.01 : 1.0)));
  }
  for (int i = 0; i < n; ++i) {
    for (int k = 1; k <= 2 && i + k < n; ++k) {
      const double r = (truth[i] - truth[i + k]).norm() + rng.normal(0, 0.02);
      p.graph.add(std::make_shared<RangeFactor>(i, i + k, r, 0.05));
    }
  }
  return p;
}

// y = exp(0.3 t + 0.1) + noise, fitted for (m, c) from (0, 0).
inline Problem curve_fit(int samples, uint64_t seed) {
  Rng rng(seed);
  Problem p;
  p.initial.push_back(VecX::Zero(2));
  for (int s = 0; s < samples; ++s) {
    const double t = 5.0 * s / samples;
    const double y = std::exp(0.3 * t + 0.1) + rng.normal(0, 0.2);
    p.graph.add(std::make_shared<ExpCurveFactor>(0, t, y, 0.2));
  }
  return p;
}

// A planar trajectory of n states [q; q̇] (q ∈ R²) from (0, 0) to (10, 0) under a GP prior,
// pushed aside by smooth bumps off the straight line; starts near the straight line.
inline Problem trajectory(int n, uint64_t seed) {
  Rng rng(seed);
  Problem p;
  const int d = 2;
  const double T = 10.0, dt = T / (n - 1);
  for (int i = 0; i < n; ++i) {
    VecX x(2 * d);
    const double s = static_cast<double>(i) / (n - 1);
    x << 10.0 * s, 0.1 * std::sin(3.0 * s) + rng.normal(0, 0.05), 1.0, rng.normal(0, 0.05);
    p.initial.push_back(x);
  }
  VecX start = VecX::Zero(2 * d), goal = VecX::Zero(2 * d);
  start[2] = 1.0;
  goal << 10.0, 0.0, 1.0, 0.0;
  p.graph.add(std::make_shared<PriorFactor>(0, start, GaussianNoise::isotropic(2 * d, 1e-3)));
  p.graph.add(std::make_shared<PriorFactor>(n - 1, goal, GaussianNoise::isotropic(2 * d, 1e-3)));
  for (int i = 0; i + 1 < n; ++i)
    p.graph.add(std::make_shared<GpPriorFactor>(i, i + 1, d, dt, 1.0));
  const std::vector<Vec2> centres = {{3.0, 0.5}, {6.5, -0.5}};
  for (int i = 1; i + 1 < n; ++i) {
    for (const Vec2& c : centres) p.graph.add(std::make_shared<BumpFactor>(i, c, 1.0, 0.8, 0.2));
  }
  return p;
}

}  // namespace rhap::graph::test
