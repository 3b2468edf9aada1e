#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "stats/survival.h"

// The data of the report's curves (docs/statistics.md#figures): pure arithmetic, drawn by
// plots.h.

namespace scout::report {

/// One sample of one test's coverage series (the results database's `series` table).
struct CoveragePoint {
  std::string environment;
  std::string strategy;
  std::int64_t test = 0;
  double time = 0.0;  ///< Seconds.
  double coverage = 0.0;
  std::string variant;  ///< "" without sweeps.
};

/// A curve with a band: y[i] between low[i] and high[i] at x[i].
struct BandCurve {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
  std::vector<double> low;
  std::vector<double> high;
};

/// The coverage of one (environment, strategy) pair against time: at each time any of its tests
/// has a sample, the mean over its tests and the 95 % Student-t interval of that mean (the mean
/// itself with fewer than two tests). A test contributes from its first sample on; after its last
/// one (it exited early) its last coverage holds, since the run's coverage stopped there.
/// `points` must be ordered by (environment, strategy, test, time), as ResultsDb::series() reads
/// them; those of other pairs are skipped. No points of the pair give an empty curve.
BandCurve coverage_band(const std::vector<CoveragePoint>& points, const std::string& environment,
                        const std::string& strategy);

/// The Kaplan–Meier estimate `km` as a step function ready to draw: x, y = S(t) from (0, 1)
/// through each event time (a vertical drop there) to km.last_time, with the pointwise band
/// stepping alongside (1 before the first event).
BandCurve survival_steps(const std::string& label, const stats::KaplanMeier& km);

}  // namespace scout::report
