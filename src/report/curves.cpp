#include "report/curves.h"

#include <algorithm>
#include <map>

#include "stats/summary.h"

namespace scout::report {

BandCurve coverage_band(const std::vector<CoveragePoint>& points, const std::string& environment,
                        const std::string& strategy) {
  BandCurve curve;
  curve.label = strategy;
  // Each test's samples, in time order.
  std::map<std::int64_t, std::vector<const CoveragePoint*>> tests;
  std::vector<double> times;
  for (const CoveragePoint& p : points) {
    if (p.environment != environment || p.strategy != strategy) continue;
    tests[p.test].push_back(&p);
    times.push_back(p.time);
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  // The next sample of each test not yet past the current time.
  std::map<std::int64_t, std::size_t> next;
  for (const double t : times) {
    std::vector<double> values;
    for (const auto& [test, samples] : tests) {
      std::size_t& k = next[test];
      while (k < samples.size() && samples[k]->time <= t) ++k;
      if (k > 0) values.push_back(samples[k - 1]->coverage);
    }
    if (values.empty()) continue;
    const stats::MeanVar mv = stats::mean_var(values);
    const std::optional<stats::Interval> ci =
        stats::mean_interval(mv, static_cast<int>(values.size()));
    curve.x.push_back(t);
    curve.y.push_back(mv.mean);
    curve.low.push_back(ci ? ci->low : mv.mean);
    curve.high.push_back(ci ? ci->high : mv.mean);
  }
  return curve;
}

BandCurve survival_steps(const std::string& label, const stats::KaplanMeier& km) {
  BandCurve c;
  c.label = label;
  const auto add = [&c](double x, double y, double low, double high) {
    c.x.push_back(x);
    c.y.push_back(y);
    c.low.push_back(low);
    c.high.push_back(high);
  };
  add(0.0, 1.0, 1.0, 1.0);
  double y = 1.0, low = 1.0, high = 1.0;
  for (const stats::SurvivalStep& s : km.steps) {
    add(s.time, y, low, high);  // the level before the drop
    y = s.survival;
    low = s.lower;
    high = s.upper;
    add(s.time, y, low, high);
  }
  if (km.last_time > c.x.back()) add(km.last_time, y, low, high);
  return c;
}

}  // namespace scout::report
