#pragma once
// Wall-clock stopwatch, the one type every result reports its time in (Timings), and robust
// timing statistics (median, percentiles) for benchmarks. The machine clock may drift: report
// medians and same-run ratios.
#include <chrono>
#include <string>
#include <string_view>
#include <utility>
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

// Wall-clock milliseconds of a piece of work's named stages, in the order they first ran, and its
// total: the time measured around the whole work when set (it includes what no stage covers),
// else the stages' sum. Every result with times (a plan, a solve, a pipeline cycle, a map update,
// a segmentation) carries one.
class Timings {
 public:
  // Adds ms to the stage (created on first use, at the end of the order).
  void add(std::string_view stage, double ms);
  // The stage's milliseconds; 0 for a stage that did not run.
  double ms(std::string_view stage) const;
  bool has(std::string_view stage) const;
  void set_total_ms(double ms) { total_ms_ = ms; }
  double total_ms() const;
  const std::vector<std::pair<std::string, double>>& stages() const { return stages_; }
  // Adds every stage of `other` (each name prefixed, e.g. "plan." ) — not its total.
  void add_all(const Timings& other, std::string_view prefix = {});
  // "build 0.1 ms, solve 3.4 ms, check 0.2 ms; total 3.8 ms".
  std::string brief() const;

 private:
  std::vector<std::pair<std::string, double>> stages_;
  double total_ms_ = -1.0;  // < 0: not set
};

// Adds the time from construction to destruction (or stop()) to one stage:
//   { StageTimer t(&report.timings, "solve"); ... }
class StageTimer {
 public:
  StageTimer(Timings* timings, std::string_view stage) : timings_(timings), stage_(stage) {}
  ~StageTimer() { stop(); }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;
  // Ends the measurement early (once); returns the milliseconds added.
  double stop();

 private:
  Timings* timings_;
  std::string stage_;
  Stopwatch watch_;
  bool stopped_ = false;
};

// q-quantile (q in [0, 1]) by linear interpolation between order statistics; NaN when empty.
double quantile(std::vector<double> samples, double q);
inline double median(std::vector<double> samples) { return quantile(std::move(samples), 0.5); }

}  // namespace rhap
