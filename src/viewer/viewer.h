#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "io/config.h"
#include "viewer/controls.h"
#include "viewer/overlays.h"
#include "viewer/replay.h"

namespace scout::viewer {

/// How `scout view` (or `scout run` with a display) was asked to run.
struct ViewerOptions {
  io::Config config;             ///< Loaded, with --seed and --runtime applied.
  std::uint64_t first_test = 0;  ///< The test shown first.
  /// The overlays on at start; nullopt: the config's <default> plus the graph window.
  std::optional<OverlaySet> overlays;
  Speed speed = Speed::x1;
  /// Run to this simulated time, save `screenshot` (if any), print the frame rate and exit.
  std::optional<double> at;
  std::string screenshot;
  /// Record the run's frames (docs/viewer.md#video): a folder of numbered PNGs, or FILE.mp4.
  std::string record;
  int record_fps = 10;  ///< Frames per simulated second of a recording.
  /// Play this trace (of test `first_test`, match_trace) instead of simulating.
  std::shared_ptr<const Trace> replay;
};

/// Whether a display server is named in the environment (DISPLAY or WAYLAND_DISPLAY) and GLFW
/// can connect to it.
bool display_available();

/// Opens the window (GLFW, an OpenGL 3.3 core context, Dear ImGui) and runs until it is closed
/// or, with `at`, until that time. Returns the process exit code; throws io::InputError for an
/// unwritable screenshot path and std::runtime_error when no GL context can be had.
int run_viewer(const ViewerOptions& options);

}  // namespace scout::viewer
