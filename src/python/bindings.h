#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <vector>

#include "core/occupancy/occupancy.h"
#include "core/robot/robot.h"
#include "core/strategy/strategy.h"
#include "io/suite.h"

// The pieces of the `scout` Python module (docs/python.md), one binding function per file, and the
// conversions they share.

namespace scout::python {

namespace py = pybind11;

/// scout.Command: a command in the core's units (radians for turns), or a whole step's worth.
struct PythonCommand {
  Command command;
  bool whole_step = false;  ///< The amount is the step's maximum (`amount` left out).
};

/// The exceptions, the configuration and Simulation (simulation.cpp).
void bind_simulation(py::module_& m);
/// register_strategy, the strategy view and its random stream, Command (strategies.cpp).
void bind_strategies(py::module_& m);
/// batch, read_runs, read_series (results.cpp).
void bind_results(py::module_& m);

/// A command as Python gives it (docs/python.md#commands): a scout.Command, a kind name ("forward"
/// for a whole step's worth), or a (kind, amount) pair in config units (units; degrees for turns).
/// `max_move` and `max_turn` (units, radians) stand for an amount left out. Throws
/// py::type_error or py::value_error naming `what` ("command", "decide's result").
Command command_from_python(py::handle value, double max_move, double max_turn,
                            const std::string& what);

/// The settings of `runtime` and `set` (a mapping of parameter names to numbers or strings), read
/// with the CLI's `--runtime` and `--set` messages.
std::vector<io::Setting> settings_from_python(py::handle runtime, py::handle set);

/// A double in its shortest round-trip form, as the CLI would have been given it.
std::string shortest(double value);

/// A pose (x, y, θ in radians) as a NumPy array (x, y, θ in degrees).
py::object pose_array(double x, double y, double heading);

/// The grid map as {"p": rows × columns array, row 0 the lowest y, "origin": (x0, y0), "cell": g}.
py::dict grid_dict(const GridModel& grid);
/// The occupancy map's stored rectangle as NumPy arrays (docs/python.md).
py::dict occupancy_dict(const OccupancyGrid& map);
/// The classes of `cells` × `cells` occupancy cells centred on the cell holding `centre` (the
/// extra cell of an even width on the low side), row 0 the lowest y; unknown outside the map.
py::array_t<std::uint8_t> occupancy_patch(const OccupancyGrid& map, Vec2 centre, int cells);

}  // namespace scout::python
