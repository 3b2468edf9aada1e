// Fuzz target: a suite (or config) as `scout batch` reads it (io::load_suite_or_config).
#include <cstddef>
#include <cstdint>

#include "io/suite.h"
#include "workspace.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace scout;
  const auto path = fuzz::workspace() / "configs/fuzz-suite.xml";
  fuzz::write_input(path, data, size);
  try {
    const io::Suite suite = io::load_suite_or_config(path.string());
    for (std::size_t e = 0; e < suite.environments.size(); ++e) {
      for (std::size_t s = 0; s < suite.strategies.size(); ++s) (void)suite.scenario(e, s);
    }
  } catch (const io::InputError&) {
  }
  return 0;
}
