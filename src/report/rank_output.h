#pragma once

#include <optional>
#include <string>

#include "stats/ranking.h"

namespace scout::report {

/// A weighting chosen on the command line: a built-in application or custom weights.
struct Selection {
  std::string name;  ///< the application's name, or "custom"
  stats::Weights weights{};
};

/// The rank sums (criteria × strategies, as thesis Table 5.5), the built-in applications' scores
/// and, with a selection, its scores, as aligned plain text.
std::string rank_text(const stats::RankTable& table, const std::optional<Selection>& selection);

/// The same as one JSON object (docs/formats.md#rank-json), with "scores" only when there is a
/// selection.
std::string rank_json(const stats::RankTable& table, const std::optional<Selection>& selection);

/// Formats a score: at most 9 decimals, trailing zeros dropped (8.3, 6.9, 9).
std::string format_score(double score);

/// Parses `--weights` (docs/statistics.md#applications): six comma-separated numbers for the
/// thesis's criteria in order, or NAME=W items naming criteria (`coverage=0.5,t90=0.5`, the rest
/// 0); each a finite number ≥ 0. Throws io::InputError("", 0, …) (a usage error) otherwise.
stats::Weights parse_weights(const std::string& text);

/// The weights as `--weights` takes them: six numbers when only the thesis's criteria have
/// weight, else NAME=W for each non-zero weight.
std::string weights_text(const stats::Weights& w);

}  // namespace scout::report
