// Fuzz target: an environment file, referenced from a fixed config (configs/referenced.xml with
// its environment file replaced by the input), then built into the simulation's world.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>

#include "core/sim/simulation.h"
#include "io/config.h"
#include "workspace.h"

namespace {

/// The config that refers to the input: made once.
std::string referring_config() {
  const auto folder = scout::fuzz::workspace() / "configs";
  std::ifstream in(folder / "referenced.xml", std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "environments/open.xml";
  text.replace(text.find(from), from.size(), "environments/fuzz-environment.xml");
  const auto path = folder / "fuzz-environment-config.xml";
  scout::fuzz::write_input(path, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  return path.string();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace scout;
  static const std::string config = referring_config();
  fuzz::write_input(fuzz::workspace() / "configs/environments/fuzz-environment.xml", data, size);
  try {
    const io::Config loaded = io::load_config(config);
    (void)build_environment(loaded.scenario.environment);
  } catch (const io::InputError&) {
  }
  return 0;
}
