#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

// The run record: what one test produced, described once (docs/evaluation.md, "How to add a
// metric"). `--json`, the results database's `runs` table, its readers, the statistics' input and
// the statistics CSV are all derived from run_schema().

namespace scout {

/// The metrics of a run so far (docs/model.md, "Metrics"): what the simulation computes.
struct RunMetrics {
  std::uint64_t steps = 0;
  std::uint64_t collisions = 0;  ///< Moves undone.
  double path_length = 0.0;      ///< True distance travelled, units.
  double sim_time = 0.0;         ///< Seconds simulated.
  double completeness = 0.0;     ///< The grid's, after the last step.
  double accuracy = 0.0;
  std::uint64_t fixes = 0;  ///< Beacon fixes.
  bool early_exit = false;  ///< The robot was declared stuck and the test ended.
  double exit_time = 0.0;   ///< When it was declared, seconds (meaningful when early_exit).
  /// The strategy found nothing left to explore and the test ended (sim_time says when).
  bool complete = false;
  // Ground truth (docs/truth.md), final once the test is over.
  double coverage = 0.0;      ///< Observed / reachable truth cells.
  std::optional<double> t50;  ///< First time coverage ≥ 0.5, seconds; nullopt when never.
  std::optional<double> t90;
  std::optional<double> t99;
  double ate = 0.0;           ///< RMS error of the online belief, units.
  double ate_smoothed = 0.0;  ///< RMS error of the final (smoothed) beliefs, units.
  double map_f1 = 0.0;        ///< The thesis grid's obstacle claims against the truth.
  double map_precision = 0.0;
  double map_recall = 0.0;
  /// The occupancy map's occupied and free claims against the truth (docs/truth.md); nullopt
  /// when the run did not build the map.
  std::optional<double> occupancy_f1;
  std::optional<double> free_f1;
};

/// One sample of a run's series, taken once per simulated second: the map's feedback
/// (docs/overview.md#metrics-of-a-run) and the ground truth's coverage (docs/truth.md).
struct MapSample {
  double time = 0.0;  ///< Seconds.
  double completeness = 0.0;
  double accuracy = 0.0;
  double coverage = 0.0;
};

/// One test's record: which test it was, its metrics, and how long it took.
struct RunRecord : RunMetrics {
  std::string suite;
  std::string variant;  ///< The sweep combination, "name=value,…"; "" without sweeps.
  std::string environment;
  std::string strategy;
  std::int64_t test = 0;
  std::uint64_t seed = 0;
  double runtime = 0.0;  ///< Configured seconds per test.
  double wall_seconds = 0.0;
  /// The per-second series (the results database's `series` table; not a field of the schema).
  std::vector<MapSample> series;
  /// Fields a reader found NULL in a row written before they existed (a migrated or merged
  /// older database): unknown, not their default value (docs/evaluation.md, "Versions").
  std::vector<std::string> unknown;
};

/// How a field is stored: SQLite INTEGER (integer, unsigned, boolean), REAL or TEXT.
enum class FieldType { integer, unsigned_integer, real, boolean, text };

/// How the statistics summarise a field (docs/statistics.md).
enum class Summary {
  none,           ///< Not summarised.
  mean_ci,        ///< Mean, sample variance and 95 % CI: CSV columns KEY_mean, KEY_var.
  fraction,       ///< Fraction of tests where it is true: CSV column KEY_frac.
  censored_time,  ///< A time that may not be reached (NULL): mean of the reached ones, KEY_mean,
                  ///< and fraction reached, KEY_frac.
  survival,       ///< A time to an event, right-censored at the field `censored_at` when NULL:
                  ///< Kaplan–Meier median and CI, KEY_median, KEY_low, KEY_high, and the
                  ///< fraction reached, KEY_frac.
  outcome,        ///< A text field naming how a test ended, one of `categories` (NULL counts as
                  ///< `null_category`): per category CAT the number of tests KEY_CAT_n and
                  ///< their fraction KEY_CAT_frac.
};

/// One value of a field: nothing (NULL), or a value of the field's type.
using FieldValue =
    std::variant<std::monostate, std::int64_t, std::uint64_t, double, bool, std::string>;

/// One field of the run record.
struct RunField {
  std::string name;  ///< JSON key and database column.
  FieldType type = FieldType::real;
  std::string unit;       ///< "s", "units", "" for a pure number.
  bool nullable = false;  ///< May be NULL (JSON null).
  Summary summary = Summary::none;
  std::string key;   ///< Prefix of the statistics CSV columns (when summarised).
  bool json = true;  ///< Part of `scout run --json`.
  int since = 1;     ///< Schema version that added the column (docs/evaluation.md, "Versions").
  std::optional<double> min;  ///< Bounds a reader checks (numbers).
  std::optional<double> max;
  std::string present_iff;  ///< A boolean field: this one is non-NULL exactly when that is true.
  std::string present_doc;  ///< What that boolean means, for messages ("an early exit").
  std::string censored_at;  ///< Summary::survival: the field holding when a NULL was censored.
  std::vector<std::string> categories;  ///< Summary::outcome: the field's values, in order.
  std::string null_category;            ///< Summary::outcome: what NULL counts as.
  std::string doc;                      ///< One line for docs/evaluation.md.
  std::function<FieldValue(const RunRecord&)> get;
  std::function<void(RunRecord&, const FieldValue&)> set;  ///< Ignores NULL.
};

/// An ordered list of fields: the order of `--json` keys and of a new database's columns.
using RunSchema = std::vector<RunField>;

/// Scout's run record.
const RunSchema& run_schema();

/// The highest `since` of `schema`: the database version it writes.
int schema_version(const RunSchema& schema);

/// The fields of `schema` a database of `version` has (since ≤ version), in order.
RunSchema schema_up_to(const RunSchema& schema, int version);

/// The field called `name`, or nullptr.
const RunField* find_field(const RunSchema& schema, std::string_view name);

/// A Summary::outcome field's categories in the statistics: its values, then its null_category
/// when it has one.
std::vector<std::string> outcome_categories(const RunField& field);

/// A record of a finished test's metrics (identity and wall time left empty).
RunRecord record_of(const RunMetrics& metrics);

}  // namespace scout
