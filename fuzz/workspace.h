#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

// What every fuzz target shares (docs/reliability.md#fuzzing): a private folder holding a copy
// of the repository's configs/ (so an input's references to environment files, base configs and
// maps resolve) and a tiny map, made once per process and removed at its exit.

namespace scout::fuzz {

/// The private folder: WORKSPACE/configs is a copy of configs/, WORKSPACE/configs/maps/tiny.yaml
/// a 4 × 4 map (tiny.pgm).
const std::filesystem::path& workspace();

/// Writes `size` bytes at `data` to `path`, replacing it.
void write_input(const std::filesystem::path& path, const std::uint8_t* data, std::size_t size);

}  // namespace scout::fuzz
