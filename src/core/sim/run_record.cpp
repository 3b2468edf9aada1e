#include "core/sim/run_record.h"

#include <algorithm>

namespace scout {
namespace {

/// A field stored in a member of RunRecord (or of its RunMetrics) of type T (bool, double,
/// std::int64_t, std::uint64_t, std::string).
template <typename T, typename Of>
RunField member(std::string name, FieldType type, std::string unit, T Of::*m, std::string doc) {
  RunField f;
  f.name = std::move(name);
  f.type = type;
  f.unit = std::move(unit);
  f.doc = std::move(doc);
  f.get = [m](const RunRecord& r) { return FieldValue(r.*m); };
  f.set = [m](RunRecord& r, const FieldValue& v) {
    if (const T* x = std::get_if<T>(&v)) r.*m = *x;
  };
  return f;
}

RunField summarised(RunField f, Summary summary, std::string key) {
  f.summary = summary;
  f.key = std::move(key);
  return f;
}

RunField bounded(RunField f, std::optional<double> min, std::optional<double> max) {
  f.min = min;
  f.max = max;
  return f;
}

RunField added_in(RunField f, int version) {
  f.since = version;
  return f;
}

/// A first-passage time of the coverage (docs/truth.md): NULL when never reached, then
/// right-censored at the run's end or early exit (sim_time).
RunField passage_time(const char* name, std::optional<double> RunMetrics::*m, const char* doc) {
  return RunField{
      .name = name,
      .type = FieldType::real,
      .unit = "s",
      .nullable = true,
      .summary = Summary::survival,
      .key = name,
      .json = true,
      .since = 2,
      .min = 0.0,
      .max = std::nullopt,
      .present_iff = "",
      .present_doc = "",
      .censored_at = "sim_time",
      .categories = {},
      .null_category = "",
      .doc = doc,
      .get = [m](const RunRecord& r) { return r.*m ? FieldValue(*(r.*m)) : FieldValue(); },
      .set =
          [m](RunRecord& r, const FieldValue& v) {
            if (const double* x = std::get_if<double>(&v)) r.*m = *x;
          },
  };
}

/// A score that exists only when the run built what it scores: NULL otherwise, summarised over
/// the runs that have it.
RunField optional_score(const char* name, std::optional<double> RunMetrics::*m, const char* key,
                        int since, const char* doc) {
  return RunField{
      .name = name,
      .type = FieldType::real,
      .unit = "",
      .nullable = true,
      .summary = Summary::mean_ci,
      .key = key,
      .json = true,
      .since = since,
      .min = 0.0,
      .max = 1.0,
      .present_iff = "",
      .present_doc = "",
      .censored_at = "",
      .categories = {},
      .null_category = "",
      .doc = doc,
      .get = [m](const RunRecord& r) { return r.*m ? FieldValue(*(r.*m)) : FieldValue(); },
      .set =
          [m](RunRecord& r, const FieldValue& v) {
            if (const double* x = std::get_if<double>(&v)) r.*m = *x;
          },
  };
}

RunField no_json(RunField f) {
  f.json = false;
  return f;
}

RunSchema make_schema() {
  using enum FieldType;
  // NULL unless the robot was declared stuck: the record's own exit_time is meaningful only then.
  const RunField exit_time{
      .name = "exit_time",
      .type = real,
      .unit = "s",
      .nullable = true,
      .summary = Summary::censored_time,
      .key = "e",
      .json = true,
      .since = 1,
      .min = 0.0,
      .max = std::nullopt,
      .present_iff = "early_exit",
      .present_doc = "an early exit",
      .censored_at = "",
      .categories = {},
      .null_category = "",
      .doc = "when the robot was declared stuck; NULL unless early_exit",
      .get =
          [](const RunRecord& r) { return r.early_exit ? FieldValue(r.exit_time) : FieldValue(); },
      .set =
          [](RunRecord& r, const FieldValue& v) {
            if (const double* x = std::get_if<double>(&v)) r.exit_time = *x;
          },
  };

  // Why the test ended before its runtime: "stuck" (early_exit), "complete" (the strategy had
  // nothing left to explore), NULL when it ran its whole runtime ("end" in the statistics).
  const RunField exit_reason{
      .name = "exit_reason",
      .type = text,
      .unit = "",
      .nullable = true,
      .summary = Summary::outcome,
      .key = "exit",
      .json = true,
      .since = 3,
      .min = std::nullopt,
      .max = std::nullopt,
      .present_iff = "",
      .present_doc = "",
      .censored_at = "",
      .categories = {"complete", "stuck"},
      .null_category = "end",
      .doc =
          "why the test ended early: stuck or complete (no frontier left); NULL when it ran "
          "its whole runtime",
      .get =
          [](const RunRecord& r) {
            return r.early_exit ? FieldValue(std::string("stuck"))
                   : r.complete ? FieldValue(std::string("complete"))
                                : FieldValue();
          },
      .set =
          [](RunRecord& r, const FieldValue& v) {
            // The reason alone tells both flags (a reader may fetch it without early_exit).
            if (const std::string* x = std::get_if<std::string>(&v)) {
              r.complete = *x == "complete";
              r.early_exit = *x == "stuck";
            }
          },
  };

  return {
      no_json(member("suite", text, "", &RunRecord::suite, "the suite's name")),
      no_json(member("environment", text, "", &RunRecord::environment, "the environment's name")),
      no_json(member("strategy", text, "", &RunRecord::strategy, "the strategy's name")),
      no_json(member("test", integer, "", &RunRecord::test, "the test's index, from 0")),
      no_json(member("runtime", real, "s", &RunRecord::runtime, "configured simulated seconds")),
      summarised(bounded(member("completeness", real, "", &RunRecord::completeness,
                                "fraction of the map believed explored"),
                         0.0, 1.0),
                 Summary::mean_ci, "c"),
      summarised(bounded(member("accuracy", real, "", &RunRecord::accuracy,
                                "mean certainty of the explored cells"),
                         0.0, 1.0),
                 Summary::mean_ci, "a"),
      member("early_exit", boolean, "", &RunRecord::early_exit,
             "the robot was declared stuck and the test ended early"),
      exit_time, member("sim_time", real, "s", &RunRecord::sim_time, "seconds simulated"),
      member("steps", unsigned_integer, "", &RunRecord::steps, "steps simulated"),
      member("collisions", unsigned_integer, "", &RunRecord::collisions, "moves undone"),
      member("path_length", real, "units", &RunRecord::path_length, "true distance travelled"),
      member("seed", unsigned_integer, "", &RunRecord::seed,
             "the test's seed (stored as the signed 64-bit integer with the same bits)"),
      no_json(member("wall_seconds", real, "s", &RunRecord::wall_seconds,
                     "wall-clock time of the test")),
      // Ground truth (docs/truth.md), version 2.
      added_in(summarised(bounded(member("coverage", real, "", &RunRecord::coverage,
                                         "fraction of the reachable truth cells observed"),
                                  0.0, 1.0),
                          Summary::mean_ci, "coverage"),
               2),
      passage_time("t50", &RunMetrics::t50, "first time coverage reached 0.5; NULL when never"),
      passage_time("t90", &RunMetrics::t90, "first time coverage reached 0.9; NULL when never"),
      passage_time("t99", &RunMetrics::t99, "first time coverage reached 0.99; NULL when never"),
      added_in(summarised(bounded(member("ate", real, "units", &RunRecord::ate,
                                         "RMS error of the online belief against the truth"),
                                  0.0, std::nullopt),
                          Summary::mean_ci, "ate"),
               2),
      added_in(summarised(bounded(member("ate_smoothed", real, "units", &RunRecord::ate_smoothed,
                                         "RMS error of the final, smoothed beliefs"),
                                  0.0, std::nullopt),
                          Summary::mean_ci, "ates"),
               2),
      added_in(summarised(bounded(member("map_f1", real, "", &RunRecord::map_f1,
                                         "F1 of the grid's obstacle claims against the truth"),
                                  0.0, 1.0),
                          Summary::mean_ci, "f1"),
               2),
      added_in(bounded(member("map_precision", real, "", &RunRecord::map_precision,
                              "precision of the grid's obstacle claims"),
                       0.0, 1.0),
               2),
      added_in(bounded(member("map_recall", real, "", &RunRecord::map_recall,
                              "recall of the grid's obstacle claims"),
                       0.0, 1.0),
               2),
      // Sweeps (docs/evaluation.md, "Sweeps"), version 3: part of the key.
      added_in(no_json(member("variant", text, "", &RunRecord::variant,
                              "the sweep's variant, name=value,…; empty without sweeps")),
               3),
      // The occupancy map's scores (docs/truth.md), version 3.
      optional_score("occupancy_f1", &RunMetrics::occupancy_f1, "of1", 3,
                     "F1 of the occupancy map's occupied cells; NULL when it was not built"),
      optional_score("free_f1", &RunMetrics::free_f1, "ff1", 3,
                     "F1 of the occupancy map's free cells; NULL when it was not built"),
      exit_reason,  // version 3
  };
}

}  // namespace

const RunSchema& run_schema() {
  static const RunSchema schema = make_schema();
  return schema;
}

int schema_version(const RunSchema& schema) {
  int version = 1;
  for (const RunField& f : schema) version = std::max(version, f.since);
  return version;
}

RunSchema schema_up_to(const RunSchema& schema, int version) {
  RunSchema out;
  for (const RunField& f : schema) {
    if (f.since <= version) out.push_back(f);
  }
  return out;
}

const RunField* find_field(const RunSchema& schema, std::string_view name) {
  for (const RunField& f : schema) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

std::vector<std::string> outcome_categories(const RunField& field) {
  std::vector<std::string> out = field.categories;
  if (!field.null_category.empty()) out.push_back(field.null_category);
  return out;
}

RunRecord record_of(const RunMetrics& metrics) {
  RunRecord r;
  static_cast<RunMetrics&>(r) = metrics;
  return r;
}

}  // namespace scout
