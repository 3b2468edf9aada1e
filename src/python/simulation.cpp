#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>

#include "core/random/rng.h"
#include "core/sim/parameters.h"
#include "core/sim/simulation.h"
#include "io/config.h"
#include "io/values.h"
#include "python/bindings.h"

namespace scout::python {

namespace {

/// A loaded config, shared by the simulations made from it.
struct PythonConfig {
  std::shared_ptr<const io::Config> config;
};

/// The value of one run-record field as Python sees it (None for NULL).
py::object field_value(const FieldValue& v) {
  return std::visit(
      [](const auto& x) -> py::object {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::monostate>) {
          return py::none();
        } else {
          return py::cast(x);
        }
      },
      v);
}

/// One test of a config (docs/python.md#simulation): the core's Simulation with the spec and
/// environment it shares.
class PythonSimulation {
 public:
  PythonSimulation(const PythonConfig& config, std::optional<std::uint64_t> seed, std::int64_t test,
                   std::optional<std::string> strategy, py::handle runtime, py::handle set,
                   std::optional<std::uint64_t> test_seed_override, bool occupancy)
      : config_(config.config) {
    const std::vector<io::Setting> settings = settings_from_python(runtime, set);
    ScenarioSpec spec = config_->scenario;
    if (seed) spec.base_seed = *seed;
    spec.build_occupancy = occupancy;
    if (strategy) {
      const StrategyInfo* info = find_strategy(*strategy);
      if (info == nullptr) {
        throw io::InputError(
            "", 0,
            "unknown strategy " + io::quote(*strategy) + "; known strategies: " + strategy_names());
      }
      spec.strategy = info->name;
      spec.strategy_params = default_params(*info);
    }
    io::apply_settings(spec, settings);
    // Any test index names a test, as in a batch with more --tests than the config's.
    if (test < 0 || test >= io::kMaxTests) {
      throw io::InputError("", 0,
                           "test must be an integer from 0 to " +
                               std::to_string(io::kMaxTests - 1) + ", got " + std::to_string(test));
    }
    env_ = build_environment(spec.environment);
    // The io layer validated the config and the settings; a defect here would be a Python-side
    // combination the loaders never see, so it is refused the same way rather than asserted.
    const std::vector<ParameterDefect> defects = validate(spec, env_.get());
    if (!defects.empty()) {
      throw io::InputError(config_->path, 0,
                           defects.front().describe(defects.front().parameter != nullptr
                                                        ? defects.front().parameter->name
                                                        : "scenario"));
    }
    spec_ = std::make_shared<const ScenarioSpec>(std::move(spec));
    test_ = test;
    // The seed of test `test`, derived exactly as `scout run` derives it, unless given.
    const std::uint64_t test_seed_value =
        test_seed_override.value_or(test_seed(spec_->base_seed, spec_->environment.name,
                                              spec_->strategy, static_cast<std::uint64_t>(test)));
    sim_ = std::make_unique<Simulation>(spec_, env_, test_seed_value);
  }

  void step(py::handle command) {
    if (sim_->finished()) throw std::runtime_error("the test is over (finished is True)");
    if (command.is_none()) {
      sim_->step();
    } else {
      const double dt = sim_->dt();
      sim_->step(command_from_python(command, spec_->robot.move_rate * dt,
                                     spec_->robot.turn_rate * dt, "command"));
    }
  }

  void run() {
    // A Python strategy takes the GIL back for each decision; a C++ one runs without it. Every
    // few thousand steps the GIL is taken to let Ctrl-C (KeyboardInterrupt) stop the run.
    constexpr std::uint64_t kSignalCheck = 4096;
    py::gil_scoped_release release;
    while (!sim_->finished()) {
      sim_->step();
      if (sim_->last().step % kSignalCheck == 0) {
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      }
    }
  }

  py::dict metrics() const {
    RunRecord record = record_of(sim_->metrics());
    record.seed = sim_->seed();
    py::dict d;
    for (const RunField& f : run_schema()) {
      if (f.json) d[py::str(f.name)] = field_value(f.get(record));
    }
    return d;
  }

  py::object scan() const {
    const auto beams = sim_->beams();
    py::array_t<double> a({static_cast<py::ssize_t>(beams.size()), py::ssize_t{3}});
    double* out = a.mutable_data();
    for (const Beam& b : beams) {
      *out++ = radians_to_degrees(b.bearing);
      *out++ = b.range ? *b.range : std::nan("");
      *out++ = b.beacon ? 1.0 : 0.0;
    }
    return a;
  }

  /// ExplorationEnv's observation (env.py): the last step's first `beams` beams as rows
  /// (bearing °, range or -1, beacon 0/1) padded with (0, -1, 0), and (x, y, θ°, σx², σy²).
  py::tuple observation(py::ssize_t beams) const {
    if (beams < 1) throw py::value_error("beams must be ≥ 1");
    py::array_t<double> scan({beams, py::ssize_t{3}});
    double* out = scan.mutable_data();
    const auto cast = sim_->beams();
    for (py::ssize_t k = 0; k < beams; ++k, out += 3) {
      if (k < static_cast<py::ssize_t>(cast.size())) {
        const Beam& b = cast[static_cast<std::size_t>(k)];
        out[0] = radians_to_degrees(b.bearing);
        out[1] = b.range ? *b.range : -1.0;
        out[2] = b.beacon ? 1.0 : 0.0;
      } else {
        out[0] = 0.0;
        out[1] = -1.0;
        out[2] = 0.0;
      }
    }
    const StepRecord& last = sim_->last();
    py::array_t<double> belief(5);
    double* b = belief.mutable_data();
    b[0] = last.belief.position.x;
    b[1] = last.belief.position.y;
    b[2] = radians_to_degrees(last.belief.heading);
    b[3] = last.var_x;
    b[4] = last.var_y;
    return py::make_tuple(scan, belief);
  }

  py::object series() const {
    const auto& samples = sim_->samples();
    const auto n = static_cast<py::ssize_t>(samples.size());
    py::array_t<double> time(n), completeness(n), accuracy(n), coverage(n);
    for (py::ssize_t k = 0; k < n; ++k) {
      const MapSample& s = samples[static_cast<std::size_t>(k)];
      time.mutable_data()[k] = s.time;
      completeness.mutable_data()[k] = s.completeness;
      accuracy.mutable_data()[k] = s.accuracy;
      coverage.mutable_data()[k] = s.coverage;
    }
    py::dict d;
    d["time"] = time;
    d["completeness"] = completeness;
    d["accuracy"] = accuracy;
    d["coverage"] = coverage;
    return d;
  }

  const Simulation& sim() const { return *sim_; }
  const ScenarioSpec& spec() const { return *spec_; }
  std::int64_t test() const { return test_; }

 private:
  std::shared_ptr<const io::Config> config_;
  std::shared_ptr<const ScenarioSpec> spec_;
  std::shared_ptr<const Environment> env_;
  std::unique_ptr<Simulation> sim_;
  std::int64_t test_ = 0;
};

}  // namespace

void bind_simulation(py::module_& m) {
  static py::exception<io::InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<io::SystemError> system_error(m, "SystemError", PyExc_OSError);
  input_error.doc() =
      "Bad input (a config, suite, database or argument): the message is the CLI's "
      "'FILE:LINE: what is wrong'.";
  system_error.doc() = "A failure of the machine (disk full, I/O error), as the CLI's exit 1.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const io::InputError& e) {
      PyErr_SetString(input_error.ptr(), e.located().c_str());
    } catch (const io::SystemError& e) {
      PyErr_SetString(system_error.ptr(), e.located().c_str());
    }
  });

  py::class_<PythonConfig>(m, "Config", "A loaded, validated configuration file (load_config).")
      .def_property_readonly(
          "path", [](const PythonConfig& c) { return c.config->path; }, "The path as given.")
      .def_property_readonly(
          "tests", [](const PythonConfig& c) { return c.config->tests; }, "Tests in sequence.")
      .def_property_readonly(
          "seed", [](const PythonConfig& c) { return c.config->scenario.base_seed; },
          "The base seed.")
      .def_property_readonly(
          "strategy", [](const PythonConfig& c) { return c.config->scenario.strategy; },
          "The strategy's canonical name.")
      .def_property_readonly(
          "strategy_params",
          [](const PythonConfig& c) {
            const auto& p = c.config->scenario.strategy_params;
            return std::map<std::string, double>(p.begin(), p.end());
          },
          "The strategy's resolved parameters (the config's units).")
      .def_property_readonly(
          "environment", [](const PythonConfig& c) { return c.config->scenario.environment.name; },
          "The environment's name.")
      .def_property_readonly(
          "runtime", [](const PythonConfig& c) { return c.config->scenario.runtime; },
          "Simulated seconds per test.")
      .def_property_readonly(
          "step_rate", [](const PythonConfig& c) { return c.config->scenario.step_rate; },
          "Steps per simulated second.")
      .def("__repr__", [](const PythonConfig& c) {
        return "<scout.Config " + io::quote(c.config->path) + ": " + c.config->scenario.strategy +
               " in " + io::quote(c.config->scenario.environment.name) + ">";
      });

  m.def(
      "load_config",
      [](const std::string& path) {
        return PythonConfig{std::make_shared<const io::Config>(io::load_config(path))};
      },
      py::arg("path"),
      "Loads and validates a config file; raises scout.InputError with the CLI's message.");

  py::class_<PythonSimulation>(m, "Simulation",
                               "One test of a config, stepped or run (docs/python.md).")
      .def(py::init<const PythonConfig&, std::optional<std::uint64_t>, std::int64_t,
                    std::optional<std::string>, py::handle, py::handle,
                    std::optional<std::uint64_t>, bool>(),
           py::arg("config"), py::arg("seed") = py::none(), py::arg("test") = 0,
           py::arg("strategy") = py::none(), py::kw_only(), py::arg("runtime") = py::none(),
           py::arg("set") = py::none(), py::arg("test_seed") = py::none(),
           py::arg("occupancy") = false,
           "Test `test` of `config` (base seed `seed`, else the config's), with `strategy` (a "
           "registered name, default parameters) instead of the config's, `runtime` seconds and "
           "`set` parameters ({'robot.noise': 0.1}) as the CLI's --runtime and --set; `test_seed` "
           "(a run's own seed, as metrics() and the database report it) instead of the derived "
           "one; `occupancy`: build the occupancy map even when nothing in the run needs it.")
      .def("step", &PythonSimulation::step, py::arg("command") = py::none(),
           "Advances one step: the strategy decides (None), or the robot executes `command`.")
      .def("run", &PythonSimulation::run, "Steps until the test is over.")
      .def("metrics", &PythonSimulation::metrics,
           "The test's metrics: the same dict as `scout run --json`.")
      .def(
          "grid", [](const PythonSimulation& s) { return grid_dict(s.sim().behaviour().grid()); },
          "The grid map: {'p': rows × columns, row 0 lowest y; 'origin': (x0, y0); 'cell': g}.")
      .def(
          "occupancy",
          [](const PythonSimulation& s) {
            const Behaviour& b = s.sim().behaviour();
            if (!b.builds_occupancy()) {
              throw std::runtime_error(
                  "this run builds no occupancy map: pass occupancy=True, use a lidar, an "
                  "<occupancy> element or a strategy that reads the map");
            }
            return occupancy_dict(b.occupancy());
          },
          "The occupancy map's stored cells: {'classes': rows × columns uint8 (0 unknown, 1 "
          "free, 2 occupied), 'log_odds': float32 (NaN when unknown), row 0 lowest y; 'origin': "
          "(x0, y0); 'cell': c}.")
      .def(
          "_occupancy_patch",
          [](const PythonSimulation& s, int cells) {
            const Behaviour& b = s.sim().behaviour();
            if (!b.builds_occupancy()) throw std::runtime_error("this run builds no occupancy map");
            if (cells < 1 || cells > 4096) {
              throw std::invalid_argument("the patch must be 1 to 4096 cells wide, got " +
                                          std::to_string(cells));
            }
            return occupancy_patch(b.occupancy(), b.belief().position, cells);
          },
          py::arg("cells"),
          "ExplorationEnv's occupancy patch: cells × cells classes centred on the believed "
          "position's cell.")
      .def("_observation", &PythonSimulation::observation, py::arg("beams"),
           "ExplorationEnv's observation: (scan rows padded to `beams`, belief and variances).")
      .def("series", &PythonSimulation::series,
           "Completeness and accuracy at each whole simulated second so far.")
      .def_property_readonly(
          "time", [](const PythonSimulation& s) { return s.sim().last().time; },
          "Simulated seconds so far.")
      .def_property_readonly(
          "steps", [](const PythonSimulation& s) { return s.sim().last().step; }, "Steps so far.")
      .def_property_readonly(
          "total_steps", [](const PythonSimulation& s) { return s.sim().total_steps(); },
          "Steps of the whole runtime.")
      .def_property_readonly(
          "dt", [](const PythonSimulation& s) { return s.sim().dt(); }, "Seconds per step.")
      .def_property_readonly(
          "max_move",
          [](const PythonSimulation& s) { return s.spec().robot.move_rate * s.sim().dt(); },
          "The largest move one step may execute, units.")
      .def_property_readonly(
          "max_turn",
          [](const PythonSimulation& s) {
            return radians_to_degrees(s.spec().robot.turn_rate * s.sim().dt());
          },
          "The largest turn one step may execute, degrees.")
      .def_property_readonly(
          "early_exit", [](const PythonSimulation& s) { return s.sim().metrics().early_exit; },
          "The robot was declared stuck and the test ended early.")
      .def_property_readonly(
          "finished", [](const PythonSimulation& s) { return s.sim().finished(); },
          "The runtime is simulated or the robot was declared stuck.")
      .def_property_readonly(
          "seed", [](const PythonSimulation& s) { return s.sim().seed(); },
          "The test's seed (derived from the base seed, environment, strategy and test).")
      .def_property_readonly("test", &PythonSimulation::test, "The test's index.")
      .def_property_readonly(
          "strategy", [](const PythonSimulation& s) { return s.spec().strategy; },
          "The strategy's name.")
      .def_property_readonly(
          "pose",
          [](const PythonSimulation& s) {
            const Pose& p = s.sim().pose();
            return pose_array(p.position.x, p.position.y, p.heading);
          },
          "The true pose (x, y, θ in degrees).")
      .def_property_readonly(
          "belief",
          [](const PythonSimulation& s) {
            const Pose& p = s.sim().last().belief;
            return pose_array(p.position.x, p.position.y, p.heading);
          },
          "The believed pose (x, y, θ in degrees).")
      .def_property_readonly(
          "variance",
          [](const PythonSimulation& s) {
            py::array_t<double> a(2);
            a.mutable_data()[0] = s.sim().last().var_x;
            a.mutable_data()[1] = s.sim().last().var_y;
            return a;
          },
          "The belief's variances (σx², σy²), units².")
      .def_property_readonly("scan", &PythonSimulation::scan,
                             "The last step's beams: one row (bearing in degrees from the heading, "
                             "range or NaN, beacon 0/1) per beam.")
      .def_property_readonly(
          "collided", [](const PythonSimulation& s) { return s.sim().last().motion.collided; },
          "The last step's move collided and was undone.")
      .def_property_readonly(
          "completeness", [](const PythonSimulation& s) { return s.sim().last().completeness; },
          "The grid's completeness after the last step.")
      .def_property_readonly(
          "accuracy", [](const PythonSimulation& s) { return s.sim().last().accuracy; },
          "The grid's accuracy after the last step.")
      .def_property_readonly(
          "coverage", [](const PythonSimulation& s) { return s.sim().last().coverage; },
          "The ground truth's coverage after the last step: observed / reachable cells.");
}

}  // namespace scout::python
