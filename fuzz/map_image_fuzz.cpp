// Fuzz target: a map image (PGM or PNG; io::decode_map_image), then loaded as a map through a
// fixed YAML that names it (io::load_map).
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/map_yaml.h"
#include "workspace.h"

namespace {

std::string image_yaml() {
  const auto path = scout::fuzz::workspace() / "configs/maps/fuzz-image.yaml";
  const std::string text =
      "image: fuzz-image.img\nresolution: 0.1\norigin: [-1.0, -2.0, 0.0]\nnegate: 0\n"
      "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  scout::fuzz::write_input(path, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  return path.string();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace scout;
  static const std::string yaml = image_yaml();
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    (void)io::decode_map_image(bytes, "fuzz-image.img", 1);
  } catch (const io::InputError&) {
  }
  fuzz::write_input(fuzz::workspace() / "configs/maps/fuzz-image.img", data, size);
  try {
    (void)io::load_map(yaml, io::UnknownPixels::obstacle);
  } catch (const io::InputError&) {
  }
  return 0;
}
