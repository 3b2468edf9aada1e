#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace scout::stats {

/// One run's time to an event (e.g. t90, docs/truth.md): the time it was reached, or the time
/// observation stopped without it (right-censored: the run's end or early exit).
struct SurvivalTime {
  double time = 0.0;
  bool reached = false;  ///< False when censored at `time`.
};

/// How the pointwise confidence band of S(t) is built from Greenwood's variance.
enum class SurvivalBand {
  log_log,  ///< log(−log S) ± z·se (Kalbfleisch–Prentice): always inside [0, 1]; the default.
  log,      ///< log S ± z·se, capped at 1 (R's survfit default).
};

/// The Kaplan–Meier estimate at one event time.
struct SurvivalStep {
  double time = 0.0;
  std::size_t at_risk = 0;  ///< Runs with time ≥ this time (censored ones there included).
  std::size_t events = 0;   ///< Runs reaching the event at this time.
  double survival = 1.0;    ///< S(t): the estimated fraction not yet reached just after t.
  double std_error = 0.0;   ///< Greenwood: S·√Σ d/(n(n − d)).
  double lower = 1.0;       ///< Pointwise band at the chosen confidence.
  double upper = 1.0;
};

/// The Kaplan–Meier estimator of right-censored times, with its median and the fraction reached.
struct KaplanMeier {
  std::size_t runs = 0;
  std::size_t events = 0;
  std::vector<SurvivalStep> steps;  ///< One per distinct event time, ascending.
  double last_time = 0.0;           ///< t_max: the largest time, reached or censored.
  double fraction_reached = 0.0;    ///< 1 − S(t_max).
  /// The smallest event time with S ≤ 1/2; nullopt when S stays above (more than half censored
  /// before reaching it).
  std::optional<double> median;
  /// The median's confidence interval by inverting the pointwise band (Brookmeyer–Crowley
  /// style): the smallest event times at which the lower and the upper band reach ≤ 1/2;
  /// nullopt when the band never does (an open-ended interval).
  std::optional<double> median_lower;
  std::optional<double> median_upper;
};

/// The Kaplan–Meier estimate of `times` (any order, finite times ≥ 0, at least one) at
/// `confidence` in (0, 1). A censored time equal to an event time counts as at risk there.
KaplanMeier kaplan_meier(std::span<const SurvivalTime> times, double confidence = 0.95,
                         SurvivalBand band = SurvivalBand::log_log);

/// The log-rank (Mantel–Cox) comparison of two groups' survival.
struct LogRank {
  double observed_a = 0.0;  ///< Events in group a.
  double expected_a = 0.0;  ///< Σ over event times of d·n_a/n under equal hazards.
  double observed_b = 0.0;
  double expected_b = 0.0;
  double variance = 0.0;    ///< Σ n_a·n_b·d·(n − d) / (n²·(n − 1)) (hypergeometric).
  double chi_square = 0.0;  ///< (O_a − E_a)² / variance, 0 when the variance is 0.
  double p_value = 1.0;     ///< P(χ²₁ > chi_square) = erfc(√(chi_square / 2)).
};

/// The log-rank test of equal survival in groups a and b (each at least one time).
LogRank log_rank(std::span<const SurvivalTime> a, std::span<const SurvivalTime> b);

}  // namespace scout::stats
