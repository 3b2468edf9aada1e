#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <string>
#include <vector>

#include "eval/batch.h"
#include "io/config.h"
#include "io/suite.h"
#include "python/bindings.h"
#include "results/database.h"

namespace scout::python {

namespace {

/// `scout batch SUITE --db DB` from Python (docs/python.md#batch).
py::dict batch(const std::string& suite_path, const std::string& db, int jobs, py::handle shard,
               std::optional<std::int64_t> tests, py::handle runtime, py::handle set) {
  if (jobs < 1 || jobs > 1024) throw io::InputError("", 0, "jobs must be 1 to 1024");
  if (tests && (*tests < 1 || *tests > io::kMaxTests)) {
    throw io::InputError("", 0,
                         "tests must be an integer from 1 to " + std::to_string(io::kMaxTests));
  }
  eval::BatchOptions options;
  options.jobs = jobs;
  if (!shard.is_none()) {
    const std::string text =
        py::isinstance<py::str>(shard) ? shard.cast<std::string>() : std::string();
    const std::optional<eval::Shard> s = eval::parse_shard(text);
    if (!s) {
      throw io::InputError("", 0,
                           "shard must be \"K/N\" with 0 ≤ K < N ≤ 1000000, got " +
                               py::str(py::repr(shard)).cast<std::string>());
    }
    options.shard = *s;
  }
  const std::vector<io::Setting> settings = settings_from_python(runtime, set);
  io::Suite suite = io::load_suite_or_config(suite_path);
  if (tests) suite.tests = static_cast<int>(*tests);
  io::apply_settings(suite, settings);
  eval::BatchSummary s;
  {
    // Workers run C++ strategies without the GIL; a Python strategy takes it for each decision.
    py::gil_scoped_release release;
    eval::prepare_database(suite, db);
    s = eval::run_batch(suite, db, options);
  }
  py::dict d;
  d["total"] = s.total;
  d["resumed"] = s.resumed;
  d["ran"] = s.ran;
  d["wall_seconds"] = s.wall_seconds;
  return d;
}

/// One column of `rows` as a NumPy array of the field's type; a nullable field is float64 with
/// NaN for NULL, text is an array of str.
py::object column(const RunField& field, const std::vector<RunRecord>& rows) {
  const auto n = static_cast<py::ssize_t>(rows.size());
  if (field.type == FieldType::text) {
    py::list values;
    for (const RunRecord& r : rows) {
      const FieldValue v = field.get(r);
      values.append(std::holds_alternative<std::string>(v) ? std::get<std::string>(v) : "");
    }
    return py::module_::import("numpy").attr("array")(values, py::arg("dtype") = "str");
  }
  if (field.nullable || field.type == FieldType::real) {
    py::array_t<double> a(n);
    for (py::ssize_t k = 0; k < n; ++k) {
      const FieldValue v = field.get(rows[static_cast<std::size_t>(k)]);
      double x = std::nan("");
      if (const auto* d = std::get_if<double>(&v)) x = *d;
      if (const auto* i = std::get_if<std::int64_t>(&v)) x = static_cast<double>(*i);
      if (const auto* u = std::get_if<std::uint64_t>(&v)) x = static_cast<double>(*u);
      if (const auto* b = std::get_if<bool>(&v)) x = *b ? 1.0 : 0.0;
      a.mutable_data()[k] = x;
    }
    return a;
  }
  const auto fill = [&](auto zero) {
    using T = decltype(zero);
    py::array_t<T> a(n);
    for (py::ssize_t k = 0; k < n; ++k) {
      const FieldValue v = field.get(rows[static_cast<std::size_t>(k)]);
      const T* x = std::get_if<T>(&v);
      a.mutable_data()[k] = x != nullptr ? *x : zero;
    }
    return py::object(std::move(a));
  };
  switch (field.type) {
    case FieldType::integer:
      return fill(std::int64_t{0});
    case FieldType::unsigned_integer:
      return fill(std::uint64_t{0});
    case FieldType::boolean:
      return fill(false);
    default:
      return fill(0.0);
  }
}

/// Every row of a results database's `runs`, as columns (docs/python.md#results).
py::dict read_runs(const std::string& db) {
  std::vector<RunRecord> rows;
  {
    py::gil_scoped_release release;
    results::ResultsDb file(db, results::ResultsDb::Mode::read_only);
    rows = file.rows();
  }
  py::dict d;
  for (const RunField& f : run_schema()) d[py::str(f.name)] = column(f, rows);
  return d;
}

/// The per-second series of a results database's runs (its `series` table, docs/formats.md),
/// one row per sample ordered by (variant, environment, strategy, test, time); empty arrays for a
/// database made before version 2 (docs/python.md#results).
py::dict read_series(const std::string& db) {
  std::vector<results::SeriesRow> rows;
  {
    py::gil_scoped_release release;
    results::ResultsDb file(db, results::ResultsDb::Mode::read_only);
    rows = file.series();
  }
  const auto n = static_cast<py::ssize_t>(rows.size());
  py::list variant, environment, strategy;
  py::array_t<std::int64_t> test(n);
  py::array_t<double> time(n), completeness(n), accuracy(n), coverage(n);
  for (py::ssize_t k = 0; k < n; ++k) {
    const results::SeriesRow& r = rows[static_cast<std::size_t>(k)];
    variant.append(r.variant);
    environment.append(r.environment);
    strategy.append(r.strategy);
    test.mutable_data()[k] = r.test;
    time.mutable_data()[k] = r.sample.time;
    completeness.mutable_data()[k] = r.sample.completeness;
    accuracy.mutable_data()[k] = r.sample.accuracy;
    coverage.mutable_data()[k] = r.sample.coverage;
  }
  py::dict d;
  d["variant"] = py::array(variant);
  d["environment"] = py::array(environment);
  d["strategy"] = py::array(strategy);
  d["test"] = test;
  d["time"] = time;
  d["completeness"] = completeness;
  d["accuracy"] = accuracy;
  d["coverage"] = coverage;
  return d;
}

}  // namespace

void bind_results(py::module_& m) {
  m.def("batch", &batch, py::arg("suite"), py::arg("db"), py::arg("jobs") = 1, py::kw_only(),
        py::arg("shard") = py::none(), py::arg("tests") = py::none(),
        py::arg("runtime") = py::none(), py::arg("set") = py::none(),
        "Runs every test of a suite (or config) that `db` lacks, on `jobs` threads, as `scout "
        "batch`; returns {'total', 'resumed', 'ran', 'wall_seconds'}.");
  m.def("read_runs", &read_runs, py::arg("db"),
        "Every row of a results database's runs table, ordered by (environment, strategy, "
        "test): a dict of the run schema's columns as NumPy arrays.");
  m.def("read_series", &read_series, py::arg("db"),
        "A results database's per-second series (variant, environment, strategy, test, time, "
        "completeness, accuracy, coverage) as a dict of NumPy arrays.");
}

}  // namespace scout::python
