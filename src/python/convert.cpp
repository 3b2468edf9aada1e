#include <pybind11/numpy.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>

#include "io/values.h"
#include "python/bindings.h"

namespace scout::python {

namespace {
/// The kind a command's name spells, or nullopt.
std::optional<CommandKind> kind_of(std::string_view name) {
  for (CommandKind k : {CommandKind::none, CommandKind::forward, CommandKind::backward,
                        CommandKind::left, CommandKind::right}) {
    if (command_name(k) == name) return k;
  }
  return std::nullopt;
}

std::string kind_names() {
  return "none, forward, backward, left or right";
}

std::string shown(py::handle value) {
  return io::quote(py::str(py::repr(value)).cast<std::string>());
}

/// A real number that is not a bool (True is not an amount).
std::optional<double> number_of(py::handle value) {
  if (py::isinstance<py::bool_>(value)) return std::nullopt;
  if (!py::isinstance<py::float_>(value) && !py::isinstance<py::int_>(value) &&
      !py::hasattr(value, "__float__")) {
    return std::nullopt;
  }
  return py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>();
}
}  // namespace

Command command_from_python(py::handle value, double max_move, double max_turn,
                            const std::string& what) {
  const auto whole = [&](CommandKind k) {
    return Command{k, k == CommandKind::none ? 0.0 : is_turn(k) ? max_turn : max_move};
  };
  if (py::isinstance<PythonCommand>(value)) {
    const auto& c = value.cast<const PythonCommand&>();
    return c.whole_step ? whole(c.command.kind) : c.command;
  }
  std::string name;
  py::object amount = py::none();
  if (py::isinstance<py::str>(value)) {
    name = value.cast<std::string>();
  } else if (py::isinstance<py::tuple>(value) || py::isinstance<py::list>(value)) {
    const auto items = py::reinterpret_borrow<py::sequence>(value);
    if (items.size() != 2 || !py::isinstance<py::str>(items[0])) {
      throw py::type_error(what + " must be (kind, amount) with kind a string, got " +
                           shown(value));
    }
    name = items[0].cast<std::string>();
    amount = items[1];
  } else {
    throw py::type_error(what + " must be a scout.Command, a kind name or (kind, amount), got " +
                         shown(value));
  }
  const std::optional<CommandKind> kind = kind_of(name);
  if (!kind) {
    throw py::value_error(what + ": unknown command kind " + io::quote(name) + "; expected " +
                          kind_names());
  }
  if (amount.is_none()) return whole(*kind);
  const std::optional<double> v = number_of(amount);
  if (!v) throw py::type_error(what + ": the amount must be a number, got " + shown(amount));
  if (!std::isfinite(*v) || *v < 0.0) {
    throw py::value_error(what + ": the amount must be a finite number ≥ 0, got " + shown(amount));
  }
  return {*kind, is_turn(*kind) ? degrees_to_radians(*v) : *v};
}

std::string shortest(double value) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, ec == std::errc() ? end : buffer);
}

std::vector<io::Setting> settings_from_python(py::handle runtime, py::handle set) {
  const auto text_of = [](py::handle v, const std::string& label) {
    if (py::isinstance<py::str>(v)) return v.cast<std::string>();
    const std::optional<double> x = number_of(v);
    if (!x) throw py::type_error(label + " must be a number, got " + shown(v));
    return shortest(*x);
  };
  std::optional<std::string> runtime_text;
  if (!runtime.is_none()) runtime_text = text_of(runtime, "runtime");
  std::vector<std::string> sets;
  if (!set.is_none()) {
    if (!py::isinstance<py::dict>(set)) {
      throw py::type_error("set must be a dict of parameter names to values, got " + shown(set));
    }
    for (const auto& [name, value] : set.cast<py::dict>()) {
      if (!py::isinstance<py::str>(name)) {
        throw py::type_error("set: parameter names must be strings, got " + shown(name));
      }
      const std::string key = name.cast<std::string>();
      sets.push_back(key + "=" + text_of(value, "set[" + key + "]"));
    }
  }
  return io::parse_settings(sets, runtime_text);
}

py::object pose_array(double x, double y, double heading) {
  py::array_t<double> a(3);
  double* out = a.mutable_data();
  out[0] = x;
  out[1] = y;
  out[2] = radians_to_degrees(heading);
  return a;
}

py::dict grid_dict(const GridModel& grid) {
  std::vector<double> values;
  grid.copy_values(values);
  const auto rows = static_cast<py::ssize_t>(grid.rows());
  const auto columns = static_cast<py::ssize_t>(grid.columns());
  py::array_t<double> p({rows, columns});
  std::copy(values.begin(), values.end(), p.mutable_data());
  py::array_t<double> origin(2);
  origin.mutable_data()[0] = grid.i0() * grid.cell_size();
  origin.mutable_data()[1] = grid.j0() * grid.cell_size();
  py::dict d;
  d["p"] = p;
  d["origin"] = origin;
  d["cell"] = grid.cell_size();
  return d;
}

py::dict occupancy_dict(const OccupancyGrid& map) {
  const int rows = map.rows(), columns = map.columns();
  py::array_t<std::uint8_t> classes(
      {static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(columns)});
  py::array_t<float> log_odds({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(columns)});
  std::uint8_t* c = classes.mutable_data();
  float* l = log_odds.mutable_data();
  for (int j = map.j0(); j < map.j0() + rows; ++j) {
    for (int i = map.i0(); i < map.i0() + columns; ++i) {
      *c++ = static_cast<std::uint8_t>(map.classify(i, j));
      *l++ = map.known(i, j) ? map.log_odds(i, j) : std::numeric_limits<float>::quiet_NaN();
    }
  }
  py::array_t<double> origin(2);
  const Vec2 o = map.origin();
  origin.mutable_data()[0] = o.x;
  origin.mutable_data()[1] = o.y;
  py::dict d;
  d["classes"] = classes;
  d["log_odds"] = log_odds;
  d["origin"] = origin;
  d["cell"] = map.cell_size();
  return d;
}

py::array_t<std::uint8_t> occupancy_patch(const OccupancyGrid& map, Vec2 centre, int cells) {
  int i = 0, j = 0;
  map.cell_of(centre, i, j);
  std::vector<CellClass> classes;
  map.copy_classes(i - cells / 2, j - cells / 2, cells, cells, classes);
  py::array_t<std::uint8_t> out({static_cast<py::ssize_t>(cells), static_cast<py::ssize_t>(cells)});
  std::transform(classes.begin(), classes.end(), out.mutable_data(),
                 [](CellClass c) { return static_cast<std::uint8_t>(c); });
  return out;
}

}  // namespace scout::python
