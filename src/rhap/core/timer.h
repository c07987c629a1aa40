#pragma once
// Wall-clock stopwatch and robust timing statistics (median, percentiles) for benchmarks and
// result objects. The machine clock may drift: report medians and same-run ratios.
#include <chrono>
#include <vector>

namespace rhap {

class Stopwatch {
 public:
  Stopwatch() : start_(Clock::now()) {}
  void restart() { start_ = Clock::now(); }
  double elapsed_ms() const {
    return std::chrono::duration<double, std::milli>(Clock::now() - start_).count();
  }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_;
};

// q-quantile (q in [0, 1]) by linear interpolation between order statistics; NaN when empty.
double quantile(std::vector<double> samples, double q);
inline double median(std::vector<double> samples) { return quantile(std::move(samples), 0.5); }

}  // namespace rhap
