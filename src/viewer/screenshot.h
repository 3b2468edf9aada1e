#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace scout::viewer {

/// Encodes `width` × `height` RGBA pixels as a PNG (RGB, alpha dropped). `bottom_up` says the
/// rows run from the bottom of the image, as glReadPixels returns them.
std::string encode_png(std::span<const std::uint8_t> rgba, int width, int height, bool bottom_up);

/// Writes `png` to `path` atomically (whole or not at all, docs/overview.md#reliability); throws
/// io::InputError naming the path when it cannot.
void write_png(const std::string& path, const std::string& png);

}  // namespace scout::viewer
