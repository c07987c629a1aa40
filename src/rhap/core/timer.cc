#include "rhap/core/timer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace rhap {

void Timings::add(std::string_view stage, double ms) {
  for (auto& [name, value] : stages_)
    if (name == stage) {
      value += ms;
      return;
    }
  stages_.emplace_back(std::string(stage), ms);
}

double Timings::ms(std::string_view stage) const {
  for (const auto& [name, value] : stages_)
    if (name == stage) return value;
  return 0.0;
}

bool Timings::has(std::string_view stage) const {
  for (const auto& s : stages_)
    if (s.first == stage) return true;
  return false;
}

double Timings::total_ms() const {
  if (total_ms_ >= 0.0) return total_ms_;
  double sum = 0.0;
  for (const auto& s : stages_) sum += s.second;
  return sum;
}

void Timings::add_all(const Timings& other, std::string_view prefix) {
  for (const auto& [name, value] : other.stages_) add(std::string(prefix) + name, value);
}

std::string Timings::brief() const {
  std::ostringstream os;
  os.precision(3);
  for (size_t i = 0; i < stages_.size(); ++i)
    os << (i ? ", " : "") << stages_[i].first << " " << stages_[i].second << " ms";
  os << (stages_.empty() ? "" : "; ") << "total " << total_ms() << " ms";
  return os.str();
}

double StageTimer::stop() {
  if (stopped_) return 0.0;
  stopped_ = true;
  const double ms = watch_.elapsed_ms();
  timings_->add(stage_, ms);
  return ms;
}

double quantile(std::vector<double> samples, double q) {
  if (samples.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(samples.begin(), samples.end());
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(samples.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, samples.size() - 1);
  const double w = pos - static_cast<double>(lo);
  return samples[lo] * (1.0 - w) + samples[hi] * w;
}

}  // namespace rhap
