// Fuzz target: a config file (io::load_config) and, when it loads, the first steps of its run.
#include <cstddef>
#include <cstdint>
#include <memory>

#include "core/sim/simulation.h"
#include "io/config.h"
#include "workspace.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace scout;
  // Beside the copied configs, so file= references to environments and maps resolve.
  const auto path = fuzz::workspace() / "configs/fuzz-config.xml";
  fuzz::write_input(path, data, size);
  try {
    const io::Config config = io::load_config(path.string());
    auto spec = std::make_shared<const ScenarioSpec>(config.scenario);
    Simulation sim(spec, build_environment(spec->environment), 1);
    for (int k = 0; k < 20 && !sim.finished(); ++k) sim.step();
  } catch (const io::InputError&) {
    // Refused with a located message: what bad input must do.
  }
  return 0;
}
