// Fuzz target: a map_server YAML (io::read_map_yaml, then io::load_map with its image), placed
// beside the bundled maps and a 4 × 4 one (tiny.pgm) it may name.
#include <cstddef>
#include <cstdint>

#include "io/map_yaml.h"
#include "workspace.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace scout;
  const auto path = fuzz::workspace() / "configs/maps/fuzz.yaml";
  fuzz::write_input(path, data, size);
  try {
    (void)io::read_map_yaml(path.string());
    (void)io::load_map(path.string(), io::UnknownPixels::free);
  } catch (const io::InputError&) {
  }
  return 0;
}
