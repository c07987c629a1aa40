// rhap::distance::squared_edt against the straightforward baseline (bench/baselines) and, in
// 2-D, OpenCV's cv::distanceTransform(DIST_L2, DIST_MASK_PRECISE). Random occupancy at 5%.
// Compare rows of the same run; Arg = thread count for rhap (the baselines are single-threaded,
// OpenCV uses its own thread pool: cv::getNumThreads() is printed as a counter).
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "baselines/edt_baseline.h"
#include "baselines/opencv_edt.h"
#include "rhap/core/parallel.h"
#include "rhap/core/rng.h"
#include "rhap/distance/edt.h"

namespace {

using rhap::distance::EdtTarget;

template <int D>
rhap::grid::OccupancyGrid<D> random_grid(int64_t n, double p) {
  rhap::grid::OccupancyGrid<D> g(
      rhap::grid::GridGeometry<D>::make(rhap::Veci<D>::Constant(n), rhap::Vec<D>::Zero(), 0.05));
  rhap::Rng rng(42);
  for (int64_t i = 0; i < g.count(); ++i) g[i] = rng.bernoulli(p) ? 1 : 0;
  return g;
}

template <int D>
void BM_RhapEdt(benchmark::State& state, int64_t n) {
  const auto occ = random_grid<D>(n, 0.05);
  rhap::ScopedThreads threads(static_cast<int>(state.range(0)));
  rhap::grid::Grid<float, D> out;
  for (auto _ : state) {
    rhap::distance::squared_edt(occ, EdtTarget::kOccupied, &out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["voxels/s"] = benchmark::Counter(static_cast<double>(occ.count()),
                                                  benchmark::Counter::kIsIterationInvariantRate);
}

template <int D>
void BM_RhapSdf(benchmark::State& state, int64_t n) {
  const auto occ = random_grid<D>(n, 0.05);
  rhap::ScopedThreads threads(static_cast<int>(state.range(0)));
  rhap::grid::Grid<float, D> out;
  for (auto _ : state) {
    rhap::distance::signed_distance(occ, &out);
    benchmark::DoNotOptimize(out.data());
  }
}

template <int D>
void BM_BaselineEdt(benchmark::State& state, int64_t n) {
  const auto occ = random_grid<D>(n, 0.05);
  rhap::grid::Grid<float, D> out;
  for (auto _ : state) {
    rhap::bench::baseline_squared_edt(occ, EdtTarget::kOccupied, &out);
    benchmark::DoNotOptimize(out.data());
  }
}

// The wrapper: mask conversion + cv::distanceTransform + squaring.
void BM_OpenCvEdt(benchmark::State& state, int64_t n) {
  const auto occ = random_grid<2>(n, 0.05);
  rhap::grid::Grid<float, 2> out;
  for (auto _ : state) {
    rhap::bench::opencv_squared_edt(occ, &out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["cv_threads"] = cv::getNumThreads();
}

// cv::distanceTransform alone on a prepared free mask (OpenCV's best case; returns √d², not d²).
void BM_OpenCvDistanceTransformOnly(benchmark::State& state, int64_t n) {
  const auto occ = random_grid<2>(n, 0.05);
  cv::Mat mask(static_cast<int>(n), static_cast<int>(n), CV_8U);
  for (int64_t i = 0; i < occ.count(); ++i) mask.data[i] = occ[i] == 0 ? 255 : 0;
  cv::Mat dist;
  for (auto _ : state) {
    cv::distanceTransform(mask, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
    benchmark::DoNotOptimize(dist.data);
  }
  state.counters["cv_threads"] = cv::getNumThreads();
}

void BM_RhapEdt3(benchmark::State& state, int64_t n) { BM_RhapEdt<3>(state, n); }
void BM_RhapEdt2(benchmark::State& state, int64_t n) { BM_RhapEdt<2>(state, n); }
void BM_RhapSdf3(benchmark::State& state, int64_t n) { BM_RhapSdf<3>(state, n); }
void BM_BaselineEdt3(benchmark::State& state, int64_t n) { BM_BaselineEdt<3>(state, n); }
void BM_BaselineEdt2(benchmark::State& state, int64_t n) { BM_BaselineEdt<2>(state, n); }

#define RHAP_BENCH(fn, name, n) \
  BENCHMARK_CAPTURE(fn, name, n)->Unit(benchmark::kMillisecond)->UseRealTime()
RHAP_BENCH(BM_RhapEdt3, 128cube, 128)->Arg(1)->Arg(2);
RHAP_BENCH(BM_BaselineEdt3, 128cube, 128);
RHAP_BENCH(BM_RhapEdt3, 256cube, 256)->Arg(1)->Arg(2);
RHAP_BENCH(BM_BaselineEdt3, 256cube, 256);
RHAP_BENCH(BM_RhapSdf3, 256cube, 256)->Arg(1)->Arg(2);
RHAP_BENCH(BM_RhapEdt2, 512sq, 512)->Arg(1)->Arg(2);
RHAP_BENCH(BM_BaselineEdt2, 512sq, 512);
RHAP_BENCH(BM_OpenCvEdt, 512sq, 512);
RHAP_BENCH(BM_OpenCvDistanceTransformOnly, 512sq, 512);
RHAP_BENCH(BM_RhapEdt2, 2048sq, 2048)->Arg(1)->Arg(2);
RHAP_BENCH(BM_BaselineEdt2, 2048sq, 2048);
RHAP_BENCH(BM_OpenCvEdt, 2048sq, 2048);
RHAP_BENCH(BM_OpenCvDistanceTransformOnly, 2048sq, 2048);

}  // namespace
