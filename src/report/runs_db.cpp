#include "report/runs_db.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>

#include "core/sim/parameters.h"
#include "io/error.h"
#include "io/suite.h"
#include "results/database.h"

namespace scout::report {
namespace {

stats::Summary summary_of(Summary s) {
  switch (s) {
    case Summary::mean_ci:
      return stats::Summary::mean_ci;
    case Summary::fraction:
      return stats::Summary::fraction;
    case Summary::censored_time:
      return stats::Summary::censored_time;
    case Summary::survival:
      return stats::Summary::survival;
    case Summary::outcome:
      return stats::Summary::outcome;
    case Summary::none:
      break;
  }
  return stats::Summary::none;
}

std::optional<double> number_of(const FieldValue& v) {
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  if (const auto* u = std::get_if<std::uint64_t>(&v)) return static_cast<double>(*u);
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* b = std::get_if<bool>(&v)) return *b ? 1.0 : 0.0;
  return std::nullopt;
}

/// An outcome field's value as the index of its category; none for a value outside them.
std::optional<double> category_of(const RunField& f, const FieldValue& v) {
  const std::vector<std::string> names = outcome_categories(f);
  const std::string* text = std::get_if<std::string>(&v);
  if (text == nullptr && !std::holds_alternative<std::monostate>(v)) return std::nullopt;
  const std::string& name = text != nullptr ? *text : f.null_category;
  const auto it = std::find(names.begin(), names.end(), name);
  if (name.empty() || it == names.end()) return std::nullopt;
  return static_cast<double>(it - names.begin());
}

}  // namespace

stats::Runs stats_input(const std::vector<RunRecord>& records, const RunSchema& schema) {
  stats::Runs runs;
  std::vector<const RunField*> fields;
  for (const RunField& f : schema) {
    if (f.summary == Summary::none) continue;
    fields.push_back(&f);
    runs.columns.push_back({f.name, f.key, summary_of(f.summary), std::nullopt, {}});
    if (f.summary == Summary::outcome) runs.columns.back().categories = outcome_categories(f);
  }
  // The censoring times of the survival columns, as unsummarised columns after the others.
  const std::size_t summarised = fields.size();
  for (std::size_t i = 0; i < summarised; ++i) {
    if (fields[i]->censored_at.empty()) continue;
    std::size_t k = summarised;
    while (k < fields.size() && fields[k]->name != fields[i]->censored_at) ++k;
    if (k == fields.size()) {
      const RunField* censor = find_field(schema, fields[i]->censored_at);
      if (censor == nullptr) continue;
      fields.push_back(censor);
      runs.columns.push_back({censor->name, "", stats::Summary::none, std::nullopt});
    }
    runs.columns[i].censored_at = k;
  }
  runs.rows.reserve(records.size());
  for (const RunRecord& r : records) {
    stats::RunRow row{r.environment, r.strategy, static_cast<int>(r.test), {}, r.variant};
    row.values.reserve(fields.size());
    for (const RunField* f : fields) {
      // A field older rows lack is unknown there, left out of the statistics.
      const bool unknown =
          std::find(r.unknown.begin(), r.unknown.end(), f->name) != r.unknown.end();
      row.values.push_back(unknown                          ? std::nullopt
                           : f->summary == Summary::outcome ? category_of(*f, f->get(r))
                                                            : number_of(f->get(r)));
    }
    runs.rows.push_back(std::move(row));
  }
  return runs;
}

stats::Runs read_runs(const std::string& path, const RunSchema& schema) {
  results::ResultsDb db(path, results::ResultsDb::Mode::read_only, schema);
  // A database of an older version has only its version's criteria (docs/evaluation.md).
  const RunSchema own = schema_up_to(schema, db.version());
  std::vector<std::string> fields;
  for (const RunField& f : own) {
    if (f.summary == Summary::none) continue;
    fields.push_back(f.name);
    if (!f.present_iff.empty()) fields.push_back(f.present_iff);
    if (!f.censored_at.empty()) fields.push_back(f.censored_at);
  }
  fields.push_back("variant");
  const std::vector<RunRecord> records = db.rows(fields);
  if (records.empty()) throw io::InputError(path, 0, "the runs table has no rows");
  for (const RunField& f : own) {
    if (f.summary != Summary::outcome) continue;
    for (const RunRecord& r : records) {
      const bool unknown = std::find(r.unknown.begin(), r.unknown.end(), f.name) != r.unknown.end();
      if (unknown || category_of(f, f.get(r))) continue;
      throw io::InputError(path, 0,
                           "runs row (" + r.environment + ", " + r.strategy + ", test " +
                               std::to_string(r.test) + "): " + f.name + " is not one of " +
                               "its values");
    }
  }
  stats::Runs runs = stats_input(records, own);
  for (std::size_t i = 0; i < runs.columns.size(); ++i) {
    const std::optional<std::size_t> censor = runs.columns[i].censored_at;
    if (!censor) continue;
    for (const stats::RunRow& r : runs.rows) {
      const std::optional<double>& at = r.values[*censor];
      if (r.values[i] || (at && std::isfinite(*at) && *at >= 0.0)) continue;
      throw io::InputError(path, 0,
                           "runs row (" + r.environment + ", " + r.strategy + ", test " +
                               std::to_string(r.test) + "): " + runs.columns[i].name +
                               " is NULL and " + runs.columns[*censor].name +
                               ", when it was censored, is not a time ≥ 0");
    }
  }
  return runs;
}

std::vector<CoveragePoint> read_coverage(const std::string& path) {
  results::ResultsDb db(path, results::ResultsDb::Mode::read_only);
  std::vector<CoveragePoint> out;
  for (const results::SeriesRow& r : db.series()) {
    out.push_back({r.environment, r.strategy, r.test, r.sample.time, r.sample.coverage, r.variant});
  }
  return out;
}

SuiteOrder read_suite_order(const std::string& path) {
  results::ResultsDb db(path, results::ResultsDb::Mode::read_only);
  const results::Meta meta = db.meta();
  SuiteOrder order;
  const auto text = meta.find("configuration_text");
  if (text == meta.end()) return order;
  // Lines "environment=NAME", "strategy=NAME", "sweep=PARAMETER" then " value=V" per value
  // (eval/batch.cpp, configuration_text).
  io::Suite sweeps;
  bool in_sweep = false;
  std::size_t i = 0;
  const std::string& t = text->second;
  while (i < t.size()) {
    const std::size_t end = std::min(t.find('\n', i), t.size());
    const std::string line = t.substr(i, end - i);
    i = end + 1;
    const auto after = [&](const char* key) -> std::optional<std::string> {
      const std::string k = key;
      if (line.rfind(k, 0) != 0) return std::nullopt;
      return line.substr(k.size());
    };
    if (const auto e = after("environment=")) {
      order.environments.push_back(*e);
      in_sweep = false;
    } else if (const auto s = after("strategy=")) {
      order.strategies.push_back(*s);
      in_sweep = false;
    } else if (const auto p = after("sweep=")) {
      const Parameter* parameter = find_parameter(*p);
      in_sweep = parameter != nullptr;
      if (in_sweep) sweeps.sweeps.push_back({parameter, {}});
    } else if (const auto v = after(" value="); v && in_sweep) {
      double x = 0.0;
      const auto r = std::from_chars(v->data(), v->data() + v->size(), x);
      if (r.ec == std::errc()) sweeps.sweeps.back().values.push_back(x);
    } else if (line.empty() || line[0] != ' ') {
      in_sweep = false;
    }
  }
  if (!sweeps.sweeps.empty()) {
    for (const io::Variant& v : sweeps.variants()) order.variants.push_back(v.name);
  }
  return order;
}

std::vector<std::string> read_suites(const std::string& path) {
  results::ResultsDb db(path, results::ResultsDb::Mode::read_only);
  return db.suites();
}

}  // namespace scout::report
