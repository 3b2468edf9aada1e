#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/world/obstacle_bitmap.h"
#include "io/error.h"

// ROS map_server maps (docs/config.md, "Map environments"): the YAML through yaml-cpp, the image
// (8-bit binary PGM or PNG) through a small PGM reader and stb_image.

namespace scout::io {

/// The most pixels a map image may have (2^24).
inline constexpr std::int64_t kMaxMapPixels = std::int64_t{1} << 24;

/// What a map's unknown pixels (neither occupied nor free) become.
enum class UnknownPixels { obstacle, free };

/// A pixel's class under map_server's rule.
enum class PixelClass { free, occupied, unknown };

/// map_server's classification of a pixel whose channels (alpha left out) average
/// `mean_value` ∈ [0, 255]: p = (255 − v)/255, or v/255 when `negate`; occupied when
/// p > occupied_thresh, free when p < free_thresh, otherwise unknown.
PixelClass classify_pixel(double mean_value, bool negate, double occupied_thresh,
                          double free_thresh);

/// The values of a map_server YAML, checked.
struct MapYaml {
  std::string image;        ///< The image's path, resolved against the YAML's folder.
  long image_line = 0;      ///< The YAML line of the `image` key, for the image's errors.
  double resolution = 0.0;  ///< Units per pixel, > 0.
  double origin_x = 0.0;    ///< The lower-left corner of the image, in the map's frame.
  double origin_y = 0.0;
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
};

/// Reads and checks the YAML at `path` (image, resolution, origin [x, y, 0], occupied_thresh,
/// free_thresh required; negate 0/1 and mode trinary/scale optional). Anchors and aliases,
/// nesting deeper than the format needs, and files over 64 KiB are refused. Throws InputError
/// naming the YAML, the line and the key.
MapYaml read_map_yaml(const std::string& path);

/// An image decoded to one 8-bit grey value per pixel: the mean of its colour channels.
struct GreyImage {
  int width = 0;
  int height = 0;
  /// height · width means, row-major from the top row.
  std::vector<double> mean;
};

/// Decodes an 8-bit binary PGM (P5) or a PNG (grey, grey + alpha, RGB, RGBA; 8-bit) from
/// `bytes`; the mean of the colour channels, alpha left out. Throws InputError(file, line, …)
/// for anything else (16-bit, truncated, not an image, more than kMaxMapPixels).
GreyImage decode_map_image(const std::string& bytes, const std::string& file, long line);

/// Loads the map_server map at `yaml_path`: its obstacle pixels (occupied, and unknown when
/// `unknown` is obstacle) in the map's frame, pixel (i, j) of the image (j from the top row)
/// becoming bitmap pixel (i, rows − 1 − j). The image must be a regular file (no device, FIFO
/// or directory, also not through a symlink). Throws InputError naming the YAML.
ObstacleBitmap load_map(const std::string& yaml_path, UnknownPixels unknown);

/// The whole content of `path`, which must be a regular file of at most `max_bytes` (checked
/// on the opened file, which is opened without blocking, so a FIFO never hangs). Throws
/// InputError(file, line, …) naming `path`.
std::string read_regular_file(const std::string& path, std::size_t max_bytes,
                              const std::string& file, long line);

}  // namespace scout::io
