#pragma once
// Repeated timing of a callable: runs it at least min_reps times and until budget_ms is spent
// (capped at max_reps), and reports the median and the 99th percentile in milliseconds.
#include <functional>
#include <vector>

#include "rhap/core/timer.h"

namespace rhap::bench {

struct Timing {
  double median_ms = 0.0;
  double p99_ms = 0.0;
  int reps = 0;
};

inline Timing time_it(const std::function<void()>& fn, int min_reps = 3, double budget_ms = 1000.0,
                      int max_reps = 200) {
  std::vector<double> samples;
  Stopwatch total;
  while (static_cast<int>(samples.size()) < max_reps &&
         (static_cast<int>(samples.size()) < min_reps || total.elapsed_ms() < budget_ms)) {
    Stopwatch sw;
    fn();
    samples.push_back(sw.elapsed_ms());
  }
  return {median(samples), quantile(samples, 0.99), static_cast<int>(samples.size())};
}

}  // namespace rhap::bench
