#include <pybind11/numpy.h>

#include <cmath>
#include <memory>
#include <string>

#include "core/behaviour/behaviour.h"
#include "io/values.h"
#include "python/bindings.h"

namespace scout::python {

namespace {

constexpr const char* kExpired =
    "a strategy view is valid only during its decide() call (copy what you need)";

/// What a Python strategy's decide() sees (docs/python.md#strategies): the C++ strategy's view
/// and the run's strategy stream, attached for the duration of one call.
class PythonView {
 public:
  void attach(const StrategyView* view, Rng* random) {
    view_ = view;
    random_ = random;
  }
  const StrategyView& view() const {
    if (view_ == nullptr) throw std::runtime_error(kExpired);
    return *view_;
  }
  Rng& random() const {
    if (random_ == nullptr) throw std::runtime_error(kExpired);
    return *random_;
  }
  Command command(py::handle value) const {
    const StrategyView& v = view();
    return command_from_python(value, v.max_move(), v.max_turn(), "command");
  }

 private:
  const StrategyView* view_ = nullptr;
  Rng* random_ = nullptr;
};

/// The run's strategy stream as Python sees it, through the view it belongs to.
struct PythonRandom {
  std::shared_ptr<PythonView> view;
};

/// A strategy whose decisions a Python object makes: `decide(view)` returns a command.
class PythonStrategy final : public Strategy {
 public:
  PythonStrategy(std::string name, py::object instance)
      : what_("strategy " + name + ": decide's result"),
        instance_(std::move(instance)),
        decide_(instance_.attr("decide")),
        view_(std::make_shared<PythonView>()),
        view_object_(py::cast(view_)) {}

  ~PythonStrategy() override {
    py::gil_scoped_acquire gil;
    view_object_ = py::object();
    decide_ = py::object();
    instance_ = py::object();
  }

  Command decide(const StrategyView& view, Rng& random) override {
    py::gil_scoped_acquire gil;
    view_->attach(&view, &random);
    struct Detach {
      PythonView* view;
      ~Detach() { view->attach(nullptr, nullptr); }
    } detach{view_.get()};
    const py::object result = decide_(view_object_);
    return command_from_python(result, view.max_move(), view.max_turn(), what_);
  }

  std::string status() const override {
    py::gil_scoped_acquire gil;
    if (!py::hasattr(instance_, "status")) return {};
    return py::str(instance_.attr("status")()).cast<std::string>();
  }

 private:
  std::string what_;
  py::object instance_;
  py::object decide_;  ///< The bound method, looked up once.
  std::shared_ptr<PythonView> view_;
  py::object view_object_;  ///< The Python object of view_, passed to every call.
};

/// A parameter declared in Python: (default, min, max) or {"default":…, "min":…, "max":…,
/// "doc":…}.
StrategyParam param_from_python(const std::string& name, py::handle spec) {
  StrategyParam p{name, 0.0, 0.0, 0.0, ""};
  const auto number = [&](py::handle v, const char* what) {
    if (py::isinstance<py::bool_>(v) ||
        !(py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v))) {
      throw py::type_error("parameter " + name + ": " + what + " must be a number");
    }
    const double x = v.cast<double>();
    if (!std::isfinite(x))
      throw py::value_error("parameter " + name + ": " + what + " must be finite");
    return x;
  };
  if (py::isinstance<py::dict>(spec)) {
    const auto d = spec.cast<py::dict>();
    for (const char* key : {"default", "min", "max"}) {
      if (!d.contains(key)) {
        throw py::value_error("parameter " + name + " needs \"default\", \"min\" and \"max\"");
      }
    }
    p.default_value = number(d["default"], "default");
    p.min = number(d["min"], "min");
    p.max = number(d["max"], "max");
    if (d.contains("doc")) p.doc = py::str(d["doc"]).cast<std::string>();
  } else if (py::isinstance<py::tuple>(spec) || py::isinstance<py::list>(spec)) {
    const auto t = py::reinterpret_borrow<py::sequence>(spec);
    if (t.size() != 3) {
      throw py::value_error("parameter " + name + " must be (default, min, max)");
    }
    p.default_value = number(t[0], "default");
    p.min = number(t[1], "min");
    p.max = number(t[2], "max");
  } else {
    throw py::type_error("parameter " + name +
                         " must be (default, min, max) or a dict with default, min and max");
  }
  return p;
}

void register_python_strategy(const std::string& name, py::object factory, py::handle params,
                              const std::string& summary, py::object check) {
  if (!PyCallable_Check(factory.ptr())) throw py::type_error("factory must be callable");
  StrategyInfo info;
  info.name = name;
  info.summary = summary;
  if (!params.is_none()) {
    if (!py::isinstance<py::dict>(params)) {
      throw py::type_error("params must be a dict of names to (default, min, max)");
    }
    for (const auto& [key, spec] : params.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key)) throw py::type_error("parameter names must be strings");
      info.params.push_back(param_from_python(key.cast<std::string>(), spec));
    }
  }
  // The registry keeps entries for the life of the process, past the interpreter's: the factory
  // is deliberately never released, so no reference is dropped without the GIL or after Python
  // has shut down.
  auto* kept = new py::object(std::move(factory));
  if (!check.is_none()) {
    if (!PyCallable_Check(check.ptr())) throw py::type_error("check must be callable or None");
    auto* kept_check = new py::object(std::move(check));
    info.check = [kept_check](const StrategyParams& values) -> std::optional<std::string> {
      py::gil_scoped_acquire gil;
      py::dict args;
      for (const auto& [key, value] : values) args[py::str(key)] = value;
      const py::object why = (*kept_check)(args);
      if (why.is_none()) return std::nullopt;
      return py::str(why).cast<std::string>();
    };
  }
  info.make = [kept, name](const StrategyParams& values) -> std::unique_ptr<Strategy> {
    py::gil_scoped_acquire gil;
    py::dict args;
    for (const auto& [key, value] : values) args[py::str(key)] = value;
    py::object instance = (*kept)(args);
    if (!py::hasattr(instance, "decide")) {
      throw py::type_error("strategy " + name + ": the factory's result has no decide(view)");
    }
    return std::make_unique<PythonStrategy>(name, std::move(instance));
  };
  if (const std::optional<std::string> why = register_strategy(std::move(info))) {
    throw py::value_error(*why);
  }
}

}  // namespace

void bind_strategies(py::module_& m) {
  py::class_<PythonCommand>(m, "Command",
                            "A command: kind and amount (units; degrees for turns, or radians "
                            "with radians=True, exactly as the core holds them).")
      .def(py::init([](const std::string& kind, py::handle amount, bool radians) {
             // The same checks as a (kind, amount) pair; radians are taken as given.
             PythonCommand c;
             if (amount.is_none()) {
               c.command = command_from_python(py::str(kind), 0.0, 0.0, "scout.Command");
               c.whole_step = true;
             } else {
               c.command =
                   command_from_python(py::make_tuple(kind, amount), 0.0, 0.0, "scout.Command");
               if (radians && is_turn(c.command.kind)) c.command.amount = amount.cast<double>();
             }
             return c;
           }),
           py::arg("kind"), py::arg("amount") = py::none(), py::kw_only(),
           py::arg("radians") = false)
      .def_property_readonly(
          "kind", [](const PythonCommand& c) { return std::string(command_name(c.command.kind)); })
      .def_property_readonly(
          "amount",
          [](const PythonCommand& c) -> py::object {
            if (c.whole_step) return py::none();
            return py::float_(is_turn(c.command.kind) ? radians_to_degrees(c.command.amount)
                                                      : c.command.amount);
          },
          "Units, or degrees for turns; None for a whole step's worth.")
      .def_property_readonly(
          "amount_radians",
          [](const PythonCommand& c) -> py::object {
            if (c.whole_step) return py::none();
            return py::float_(c.command.amount);
          },
          "The core's amount: units, or radians for turns.")
      .def("__repr__", [](const PythonCommand& c) {
        std::string s = "scout.Command(\"" + std::string(command_name(c.command.kind)) + "\"";
        if (!c.whole_step) {
          s += ", " + shortest(c.command.amount);
          if (is_turn(c.command.kind)) s += ", radians=True";
        }
        return s + ")";
      });

  py::class_<PythonRandom>(m, "StrategyRandom",
                           "The run's strategy stream (the one a C++ strategy draws from).")
      .def(
          "uniform",
          [](const PythonRandom& r, py::object lo, py::object hi) {
            if (lo.is_none() && hi.is_none()) return r.view->random().uniform();
            if (lo.is_none() || hi.is_none())
              throw py::type_error("uniform() takes no or two bounds");
            return r.view->random().uniform(lo.cast<double>(), hi.cast<double>());
          },
          py::arg("lo") = py::none(), py::arg("hi") = py::none(),
          "Uniform on (0, 1], or on (lo, hi] as lo + (hi − lo)·u.")
      .def(
          "gaussian", [](const PythonRandom& r) { return r.view->random().gaussian(); },
          "A standard normal sample (Box–Muller).")
      .def(
          "next_u32", [](const PythonRandom& r) { return r.view->random().next_u32(); },
          "The next raw 32-bit PCG32 output.");

  py::class_<PythonView, std::shared_ptr<PythonView>>(
      m, "StrategyView",
      "What a strategy decides from: the robot's properties, the step, the bump sensor, the "
      "belief and grid map, the collision query and the strategy stream. Never the true pose.")
      .def_property_readonly(
          "step", [](const PythonView& v) { return v.view().step; },
          "Steps completed before this one.")
      .def_property_readonly(
          "dt", [](const PythonView& v) { return v.view().dt; }, "Seconds per step.")
      .def_property_readonly(
          "bumped", [](const PythonView& v) { return v.view().bumped; },
          "The previous command collided and was undone.")
      .def_property_readonly(
          "collision_threshold", [](const PythonView& v) { return v.view().collision_threshold; },
          "A move is blocked when its collision exceeds this.")
      .def_property_readonly(
          "width", [](const PythonView& v) { return v.view().robot.width; },
          "The footprint's length along the heading, units.")
      .def_property_readonly(
          "height", [](const PythonView& v) { return v.view().robot.height; },
          "The footprint's width across the heading, units.")
      .def_property_readonly(
          "move_rate", [](const PythonView& v) { return v.view().robot.move_rate; }, "Units/s.")
      .def_property_readonly(
          "turn_rate",
          [](const PythonView& v) { return radians_to_degrees(v.view().robot.turn_rate); },
          "Degrees/s.")
      .def_property_readonly(
          "max_move", [](const PythonView& v) { return v.view().max_move(); },
          "The largest move one step may request, units.")
      .def_property_readonly(
          "max_turn", [](const PythonView& v) { return radians_to_degrees(v.view().max_turn()); },
          "The largest turn one step may request, degrees.")
      .def_property_readonly(
          "max_turn_radians", [](const PythonView& v) { return v.view().max_turn(); },
          "The largest turn one step may request, radians, exactly as the core holds it.")
      .def_property_readonly(
          "belief",
          [](const PythonView& v) {
            const Pose p = v.view().behaviour.belief();
            return pose_array(p.position.x, p.position.y, p.heading);
          },
          "The believed pose (x, y, θ in degrees).")
      .def_property_readonly(
          "heading_radians",
          [](const PythonView& v) { return v.view().behaviour.belief().heading; },
          "The believed heading, radians in [0, 2π).")
      .def_property_readonly(
          "variance",
          [](const PythonView& v) {
            const BeliefRecord& b = v.view().behaviour.current();
            py::array_t<double> a(2);
            a.mutable_data()[0] = b.var_x;
            a.mutable_data()[1] = b.var_y;
            return a;
          },
          "The belief's variances (σx², σy²), units².")
      .def_property_readonly(
          "completeness",
          [](const PythonView& v) { return v.view().behaviour.grid().completeness(); },
          "The grid map's completeness.")
      .def_property_readonly(
          "accuracy", [](const PythonView& v) { return v.view().behaviour.grid().accuracy(); },
          "The grid map's accuracy.")
      .def(
          "grid", [](const PythonView& v) { return grid_dict(v.view().behaviour.grid()); },
          "The grid map, as Simulation.grid().")
      .def(
          "collision",
          [](const PythonView& v, py::handle command) {
            return v.view().behaviour.collision(v.command(command));
          },
          py::arg("command"), "The collision query for a move from the believed pose, in [0, 1].")
      .def(
          "blocked",
          [](const PythonView& v, py::handle command) {
            return v.view().blocked(v.command(command));
          },
          py::arg("command"), "Whether the collision query exceeds the threshold for `command`.")
      .def_property_readonly(
          "random",
          [](const std::shared_ptr<PythonView>& v) {
            v->random();  // refuses an expired view here rather than at the first draw
            return PythonRandom{v};
          },
          "The run's strategy stream.");

  m.def("register_strategy", &register_python_strategy, py::arg("name"), py::arg("factory"),
        py::arg("params") = py::none(), py::arg("summary") = "", py::arg("check") = py::none(),
        "Registers a Python strategy: factory(params) returns an object with decide(view) -> "
        "command; it then runs wherever a strategy name is accepted in this process. "
        "check(params) returns what is wrong with a combination of parameters, or None.");
}

}  // namespace scout::python
