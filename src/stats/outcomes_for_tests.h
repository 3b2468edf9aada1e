#pragma once

#include <optional>
#include <string>
#include <vector>

#include "stats/summary.h"

// For the statistics' tests only: runs written as the thesis's outcomes.

namespace scout::stats::testing {

/// One test's thesis outcome, as the tests write it.
struct Outcome {
  std::string environment;
  std::string strategy;
  int test = 0;
  double completeness = 0.0;
  double accuracy = 0.0;
  bool early_exit = false;
  double exit_time = 0.0;
};

/// The statistics' input of `outcomes`: completeness, accuracy and the censored exit time.
inline Runs runs_of(const std::vector<Outcome>& outcomes) {
  Runs runs;
  runs.columns = {{"completeness", "c", Summary::mean_ci, std::nullopt},
                  {"accuracy", "a", Summary::mean_ci, std::nullopt},
                  {"exit_time", "e", Summary::censored_time, std::nullopt}};
  for (const Outcome& o : outcomes) {
    runs.rows.push_back({o.environment,
                         o.strategy,
                         o.test,
                         {o.completeness, o.accuracy,
                          o.early_exit ? std::optional<double>(o.exit_time) : std::nullopt},
                         ""});
  }
  return runs;
}

}  // namespace scout::stats::testing
