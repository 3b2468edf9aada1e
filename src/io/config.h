#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/sim/scenario.h"
#include "io/error.h"

namespace scout::io {

class XmlElement;

/// The most tests a config, a suite or the CLI may ask for.
inline constexpr std::int64_t kMaxTests = 1'000'000'000;

/// What the viewer shows at start (the config's <display>).
struct DisplayConfig {
  int width = 800;   ///< Window width, pixels.
  int height = 800;  ///< Window height, pixels.
  /// The overlays switched on at start: the element names inside <default>, in document order
  /// (e.g. "robotV", "gridV").
  std::vector<std::string> overlays;
};

/// A loaded configuration file (docs/overview.md#configuration), every value checked.
struct Config {
  std::string path;       ///< The config's path, as given to load_config.
  ScenarioSpec scenario;  ///< Validated, in internal units (radians), defaults filled in.
  int tests = 1;          ///< Tests to run in sequence, ≥ 1.
  DisplayConfig display;
  /// The seed-style results file from <results>, resolved against the config's folder; empty
  /// when the config has none.
  std::string results_file;
};

/// Loads, validates and converts the config at `path` (and any environment files it refers
/// to). Throws InputError naming the file, the line and what was expected.
Config load_config(const std::string& path);

/// Reads an <environment> element of `file` (a config's or a suite's): inline, or following
/// file= references as a config does. Throws InputError.
EnvironmentSpec read_environment(const XmlElement& element, const std::string& file);

/// Scout's configuration DTD (the seed's Listing 1 corrected, plus Scout's extensions), which
/// every config and environment file is validated against.
std::string_view config_dtd();

}  // namespace scout::io
