#include "viewer/screenshot.h"

#include <stb_image_write.h>

#include <stdexcept>
#include <vector>

#include "core/check.h"
#include "io/atomic_file.h"

namespace scout::viewer {

std::string encode_png(std::span<const std::uint8_t> rgba, int width, int height, bool bottom_up) {
  SCOUT_CHECK(width > 0 && height > 0);
  const auto w = static_cast<std::size_t>(width), h = static_cast<std::size_t>(height);
  SCOUT_CHECK(rgba.size() == w * h * 4);
  std::vector<std::uint8_t> rgb(w * h * 3);
  for (std::size_t row = 0; row < h; ++row) {
    const std::size_t from = bottom_up ? h - 1 - row : row;
    for (std::size_t x = 0; x < w; ++x) {
      for (std::size_t k = 0; k < 3; ++k) rgb[(row * w + x) * 3 + k] = rgba[(from * w + x) * 4 + k];
    }
  }
  std::string out;
  auto sink = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<std::size_t>(size));
  };
  if (!stbi_write_png_to_func(sink, &out, width, height, 3, rgb.data(), width * 3))
    throw std::runtime_error("PNG encoding failed");
  return out;
}

void write_png(const std::string& path, const std::string& png) {
  io::AtomicFile file(path);
  file.write(png);
  file.commit();
}

}  // namespace scout::viewer
