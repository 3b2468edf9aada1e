#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace scout {

/// One sample of the coverage series: the simulated time (seconds) and observed / reachable.
struct CoverageSample {
  double time = 0.0;
  double coverage = 0.0;
};

/// The coverage of a run over time (docs/truth.md): fed once per step with the step's time and
/// the truth grid's counts, it keeps one sample per `interval` seconds and the first-passage
/// times of 50 %, 90 % and 99 %.
///
/// The sample at k·interval is the coverage after the first step whose time is at least
/// k·interval (to within 1e-9 of the interval, so that 60 steps of 1/60 s reach 1 s); a
/// first-passage time is the time of the first step at which observed ≥ level × reachable,
/// decided in integers (0.9 is exactly 90/100), so it has the step's resolution, not the
/// sample's. Times must not decrease.
class CoverageSeries {
 public:
  /// A series sampled every `interval` seconds (> 0); without `keep_samples` it keeps only the
  /// final coverage and the first-passage times (constant memory, for a run of any length).
  explicit CoverageSeries(double interval = 1.0, bool keep_samples = true);

  /// Records the state after a step at `time` seconds: `observed` of `reachable` cells.
  void record(double time, std::size_t observed, std::size_t reachable);

  /// The samples so far, at 0, interval, 2·interval, … (those the steps have reached).
  std::span<const CoverageSample> samples() const { return samples_; }
  /// The coverage of the last record (0 before any).
  double final_coverage() const { return last_; }
  /// The first step time at which coverage ≥ 0.5, nullopt when never (right-censored).
  std::optional<double> t50() const { return passage_[0]; }
  /// The first step time at which coverage ≥ 0.9, nullopt when never.
  std::optional<double> t90() const { return passage_[1]; }
  /// The first step time at which coverage ≥ 0.99, nullopt when never.
  std::optional<double> t99() const { return passage_[2]; }

 private:
  static constexpr std::size_t kPercent[3] = {50, 90, 99};
  double interval_;
  bool keep_samples_ = true;
  double last_ = 0.0;
  double last_time_ = 0.0;
  std::vector<CoverageSample> samples_;
  std::optional<double> passage_[3];
};

}  // namespace scout
