#include "core/truth/coverage_series.h"

#include <cmath>

#include "core/check.h"

namespace scout {

CoverageSeries::CoverageSeries(double interval, bool keep_samples)
    : interval_(interval), keep_samples_(keep_samples) {
  SCOUT_CHECK(std::isfinite(interval) && interval > 0.0);
}

void CoverageSeries::record(double time, std::size_t observed, std::size_t reachable) {
  SCOUT_CHECK(std::isfinite(time) && time >= last_time_ && observed <= reachable);
  last_time_ = time;
  last_ = reachable == 0 ? 0.0 : static_cast<double>(observed) / static_cast<double>(reachable);
  for (std::size_t k = 0; k < 3; ++k) {
    if (!passage_[k] && reachable > 0 && observed * 100 >= kPercent[k] * reachable) {
      passage_[k] = time;
    }
  }
  if (!keep_samples_) return;
  const double tolerance = 1e-9 * interval_;
  while (static_cast<double>(samples_.size()) * interval_ <= time + tolerance) {
    samples_.push_back({static_cast<double>(samples_.size()) * interval_, last_});
  }
}

}  // namespace scout
