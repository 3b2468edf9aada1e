// The `scout` Python module (docs/python.md): the simulator, Python strategies, batches and
// results, and ExplorationEnv (env.py, compiled in).
#include "python/bindings.h"
#include "python/env_source.h"

PYBIND11_MODULE(scout, m) {
  m.doc() =
      "Scout: simulate and evaluate autonomous exploration strategies (docs/python.md). "
      "load_config, Simulation, register_strategy, batch, read_runs, ExplorationEnv.";
  m.attr("__version__") = SCOUT_VERSION;
  scout::python::bind_simulation(m);
  scout::python::bind_strategies(m);
  scout::python::bind_results(m);
  // ExplorationEnv and its space descriptions are Python: run env.py in the module's namespace.
  namespace py = pybind11;
  const py::module_ builtins = py::module_::import("builtins");
  const py::object code =
      builtins.attr("compile")(scout::python::kEnvSource, "scout/env.py", "exec");
  builtins.attr("exec")(code, m.attr("__dict__"));
}
