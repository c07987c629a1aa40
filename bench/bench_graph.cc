// rhap::graph::solve_lm against Ceres (LM, SPARSE_NORMAL_CHOLESKY, same relative function
// tolerance) on a planner-shaped chain: N states x_i = [q_i; q̇_i] of 16 scalars (8 DoF), start and
// goal priors, constant-velocity GP priors between neighbours (full 16×16 whitening), and 22
// smooth "sphere" residuals per state and per interval midpoint (the shape of obstacle and
// GP-interpolated obstacle factors): 3N + 2 factors, H block-tridiagonal. Arg = N. Also the
// linear solve alone (banded vs sparse LDLᵀ vs dense LLᵀ) to show the banded one is linear in N.
// Compare rows of the same run; counters give iterations and final costs.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "rhap/core/rng.h"
#include "rhap/graph/factor_graph.h"
#include "rhap/graph/levenberg_marquardt.h"
#include "rhap/graph/linear_solver.h"
#include "rhap/graph/noise.h"
#ifdef RHAP_HAVE_CERES
#include "../tests/graph/graph_test_problems.h"
#include "peers/ceres_bridge.h"
#endif

namespace {

using rhap::MatX;
using rhap::VecX;
using namespace rhap::graph;

constexpr int kDof = 8;
constexpr int kState = 2 * kDof;
constexpr int kSpheres = 22;

// e = R (Φ x_i − x_j), RᵀR = Q(Δt)⁻¹.
class GpPrior : public Factor {
 public:
  GpPrior(int i, int j, double dt) : Factor({i, j}, kState), noise_(make_noise(dt)) {
    MatX Phi = MatX::Identity(kState, kState);
    Phi.topRightCorner(kDof, kDof).diagonal().setConstant(dt);
    RPhi_ = noise_.whiten(Phi);
    minusR_ = -noise_.sqrt_information();
  }
  void evaluate(const std::vector<const VecX*>& x, VecX* e, std::vector<MatX>* J) const override {
    e->noalias() = RPhi_ * *x[0];
    e->noalias() += minusR_ * *x[1];
    if (J) {
      (*J)[0] = RPhi_;
      (*J)[1] = minusR_;
    }
  }
  std::string name() const override { return "gp_prior"; }

 private:
  static GaussianNoise make_noise(double dt) {
    MatX Q = MatX::Zero(kState, kState);
    for (int a = 0; a < kDof; ++a) {
      Q(a, a) = dt * dt * dt / 3;
      Q(a, kDof + a) = Q(kDof + a, a) = dt * dt / 2;
      Q(kDof + a, kDof + a) = dt;
    }
    return GaussianNoise::covariance(Q);
  }
  GaussianNoise noise_;
  MatX RPhi_, minusR_;
};

// 22 residuals e_s = (1/σ)·exp(−‖A_s q − c_s‖²/(2ρ²)), A_s 3×8 (a stand-in for sphere FK), on
// q = q_i (unary) or on the midpoint q = (q_i + q_j)/2 + Δt/8 (q̇_i − q̇_j) (binary).
class Spheres : public Factor {
 public:
  Spheres(std::vector<int> keys, std::shared_ptr<const std::vector<MatX>> A,
          std::vector<rhap::Vec3> c, double dt)
      : Factor(std::move(keys), kSpheres), A_(std::move(A)), c_(std::move(c)), dt_(dt) {}
  void evaluate(const std::vector<const VecX*>& x, VecX* e, std::vector<MatX>* J) const override {
    const bool mid = x.size() == 2;
    VecX q = x[0]->head(kDof);
    if (mid) {
      q = 0.5 * (x[0]->head(kDof) + x[1]->head(kDof)) +
          dt_ / 8 * (x[0]->tail(kDof) - x[1]->tail(kDof));
    }
    e->resize(kSpheres);
    Eigen::Matrix<double, kSpheres, kDof> dq;
    for (int s = 0; s < kSpheres; ++s) {
      const rhap::Vec3 r = (*A_)[s] * q - c_[s];
      const double v = kInvSigma * std::exp(-r.squaredNorm() / (2 * kRho * kRho));
      (*e)[s] = v;
      dq.row(s) = -v / (kRho * kRho) * r.transpose() * (*A_)[s];
    }
    if (J) {
      for (size_t a = 0; a < x.size(); ++a) {
        MatX& Ja = (*J)[a];
        Ja.resize(kSpheres, kState);
        const double wq = mid ? 0.5 : 1.0;
        const double wv = mid ? (a == 0 ? dt_ / 8 : -dt_ / 8) : 0.0;
        Ja.leftCols(kDof) = wq * dq;
        Ja.rightCols(kDof) = wv * dq;
      }
    }
  }
  std::string name() const override { return "spheres"; }

 private:
  static constexpr double kInvSigma = 10.0;
  static constexpr double kRho = 0.5;
  std::shared_ptr<const std::vector<MatX>> A_;
  std::vector<rhap::Vec3> c_;
  double dt_;
};

struct Chain {
  FactorGraph graph;
  Values initial;
};

Chain make_chain(int n) {
  rhap::Rng rng(7);
  Chain ch;
  const double dt = 5.0 / (n - 1);
  auto A = std::make_shared<std::vector<MatX>>();
  for (int s = 0; s < kSpheres; ++s) {
    MatX As(3, kDof);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < kDof; ++c) As(r, c) = rng.normal(0, 0.3);
    A->push_back(As);
  }
  VecX start = VecX::Zero(kState), goal = VecX::Zero(kState);
  for (int a = 0; a < kDof; ++a) goal[a] = 1.0;
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / (n - 1);
    VecX x(kState);
    x.head(kDof) = s * goal.head(kDof);
    x.tail(kDof).setConstant(1.0 / 5.0);
    for (int c = 0; c < kState; ++c) x[c] += rng.normal(0, 0.01);
    ch.initial.push_back(x);
  }
  // Obstacles near the straight line.
  std::vector<rhap::Vec3> c;
  const VecX qmid = 0.5 * goal.head(kDof);
  for (int s = 0; s < kSpheres; ++s) {
    c.push_back((*A)[s] * qmid +
                rhap::Vec3(rng.normal(0, 0.3), rng.normal(0, 0.3), rng.normal(0, 0.3)));
  }
  ch.graph.add(
      std::make_shared<test::PriorFactor>(0, start, GaussianNoise::isotropic(kState, 1e-3)));
  ch.graph.add(
      std::make_shared<test::PriorFactor>(n - 1, goal, GaussianNoise::isotropic(kState, 1e-3)));
  for (int i = 0; i < n; ++i) {
    ch.graph.add(std::make_shared<Spheres>(std::vector<int>{i}, A, c, dt));
    if (i + 1 < n) {
      ch.graph.add(std::make_shared<GpPrior>(i, i + 1, dt));
      ch.graph.add(std::make_shared<Spheres>(std::vector<int>{i, i + 1}, A, c, dt));
    }
  }
  return ch;
}

void BM_SolveLm(benchmark::State& state) {
  const Chain ch = make_chain(static_cast<int>(state.range(0)));
  SolverWorkspace ws;
  Values v;
  SolveResult r;
  for (auto _ : state) {
    v = ch.initial;
    r = solve_lm(ch.graph, &v, LmParams{}, &ws);
    benchmark::DoNotOptimize(v.at(0).data());  // (a double here trips a libbenchmark 1.7 bug)
  }
  state.counters["iterations"] = r.iterations;
  state.SetLabel("final_cost=" + std::to_string(r.final_cost));
  state.counters["factors"] = ch.graph.size();
  if (!r.ok()) state.SkipWithError(r.message.c_str());
}
BENCHMARK(BM_SolveLm)->Arg(20)->Arg(40)->Arg(80)->Arg(160)->Unit(benchmark::kMicrosecond);

// The same with LmParams::gpmp2_original() (λ₀ = 100, relative tolerance 1e-2, 50 iterations).
void BM_SolveLmGpmp2Preset(benchmark::State& state) {
  const Chain ch = make_chain(static_cast<int>(state.range(0)));
  SolverWorkspace ws;
  Values v;
  SolveResult r;
  const LmParams params = LmParams::gpmp2_original();
  for (auto _ : state) {
    v = ch.initial;
    r = solve_lm(ch.graph, &v, params, &ws);
    benchmark::DoNotOptimize(v.at(0).data());  // (a double here trips a libbenchmark 1.7 bug)
  }
  state.counters["iterations"] = r.iterations;
  state.SetLabel("final_cost=" + std::to_string(r.final_cost));
}
BENCHMARK(BM_SolveLmGpmp2Preset)
    ->Arg(20)
    ->Arg(40)
    ->Arg(80)
    ->Arg(160)
    ->Unit(benchmark::kMicrosecond);

#ifdef RHAP_HAVE_CERES
void BM_CeresLm(benchmark::State& state) {
  const Chain ch = make_chain(static_cast<int>(state.range(0)));
  rhap::testing::CeresProblem problem(ch.graph, ch.initial);
  rhap::testing::CeresOptions o;
  o.linear_solver = ceres::SPARSE_NORMAL_CHOLESKY;
  o.function_tolerance = LmParams{}.relative_error_tol;  // |Δcost|/cost, as solve_lm
  o.gradient_tolerance = 1e-10;                          // Ceres' defaults for the others
  o.parameter_tolerance = 1e-8;
  o.max_num_iterations = LmParams{}.max_iterations;
  const ceres::Solver::Options opt = rhap::testing::CeresProblem::solver_options(o);
  ceres::Solver::Summary summary;
  for (auto _ : state) {
    problem.set_values(ch.initial);
    ceres::Solve(opt, &problem.problem(), &summary);
    benchmark::ClobberMemory();
  }
  state.counters["iterations"] = static_cast<double>(summary.iterations.size() - 1);
  state.SetLabel("final_cost=" + std::to_string(summary.final_cost));
  state.counters["factors"] = ch.graph.size();
}
BENCHMARK(BM_CeresLm)->Arg(20)->Arg(40)->Arg(80)->Arg(160)->Unit(benchmark::kMicrosecond);
#endif

// One damped linear solve (H + λI) δ = −g at the initial values.
void BM_LinearSolve(benchmark::State& state, LinearSolverType type) {
  const Chain ch = make_chain(static_cast<int>(state.range(0)));
  NormalEquations ne;
  ne.setup(ch.graph, ch.initial);
  ch.graph.linearize(ch.initial, &ne);
  LinearSolver solver;
  solver.prepare(ne, type);
  VecX delta;
  for (auto _ : state) {
    const bool ok = solver.solve(ne, 1e-5, false, 1e-6, &delta);
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(delta.data());
  }
}
BENCHMARK_CAPTURE(BM_LinearSolve, banded, LinearSolverType::kBanded)
    ->Arg(20)
    ->Arg(40)
    ->Arg(80)
    ->Arg(160)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_LinearSolve, sparse_ldlt, LinearSolverType::kSparse)
    ->Arg(20)
    ->Arg(40)
    ->Arg(80)
    ->Arg(160)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_LinearSolve, dense_llt, LinearSolverType::kDense)
    ->Arg(20)
    ->Arg(40)
    ->Arg(80)
    ->Arg(160)
    ->Unit(benchmark::kMicrosecond);

// One linearisation (all factors, H and g).
void BM_Linearize(benchmark::State& state) {
  const Chain ch = make_chain(static_cast<int>(state.range(0)));
  NormalEquations ne;
  ne.setup(ch.graph, ch.initial);
  for (auto _ : state) benchmark::DoNotOptimize(ch.graph.linearize(ch.initial, &ne));
}
BENCHMARK(BM_Linearize)->Arg(20)->Arg(40)->Arg(80)->Arg(160)->Unit(benchmark::kMicrosecond);

}  // namespace
