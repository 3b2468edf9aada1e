// `scout view CONFIG`: the config's tests in the interactive viewer (docs/cli.md).
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "cli/command.h"
#include "io/config.h"
#include "io/suite.h"
#ifdef SCOUT_HAVE_VIEWER
#include "viewer/recording.h"
#include "viewer/viewer.h"
#endif

namespace scout::cli {
namespace {

struct ViewOptions {
  std::string config;
  std::optional<std::uint64_t> seed;
  std::optional<int> test;
  std::optional<std::string> runtime;
  std::vector<std::string> sets;
  std::string overlays;
  std::string speed;
  std::optional<double> at;
  std::string screenshot;
  std::string replay;
  std::string record;
  std::optional<int> fps;
};

int view_command(const ViewOptions& opt) {
#ifdef SCOUT_HAVE_VIEWER
  const std::vector<io::Setting> settings = io::parse_settings(opt.sets, opt.runtime);
  viewer::ViewerOptions v;
  v.config = io::load_config(opt.config);
  ScenarioSpec& spec = v.config.scenario;
  if (opt.seed) spec.base_seed = *opt.seed;
  io::apply_settings(spec, settings);
  if (opt.test && (*opt.test < 0 || *opt.test >= v.config.tests)) {
    usage_error("--test " + std::to_string(*opt.test) + " is out of range: " + opt.config +
                " has tests 0.." + std::to_string(v.config.tests - 1));
  }
  v.first_test = static_cast<std::uint64_t>(opt.test.value_or(0));
  if (!opt.replay.empty()) {
    if (opt.test) usage_error("--replay plays the test its trace recorded: drop --test");
    // Read and matched before any window opens: a bad trace is exit 2 with its line.
    auto trace = std::make_shared<viewer::Trace>(
        viewer::read_trace(opt.replay, viewer::TraceLimits::of(spec)));
    v.first_test = viewer::match_trace(*trace, spec, static_cast<std::uint64_t>(v.config.tests));
    v.replay = std::move(trace);
  }
  if (!opt.overlays.empty()) {
    std::string bad;
    v.overlays = viewer::OverlaySet::parse(opt.overlays, bad);
    if (!v.overlays) usage_error("--overlays: unknown overlay \"" + bad + "\"");
  }
  if (opt.at && (!std::isfinite(*opt.at) || *opt.at < 0))
    usage_error("--at must be a finite number of seconds >= 0");
  if (!opt.screenshot.empty() && !opt.at) usage_error("--screenshot needs --at SECONDS");
  if (opt.fps && opt.record.empty()) usage_error("--fps needs --record DIR or FILE.mp4");
  if (opt.fps && (*opt.fps < viewer::Recorder::kMinFps || *opt.fps > viewer::Recorder::kMaxFps))
    usage_error("--fps must be a whole number from " + std::to_string(viewer::Recorder::kMinFps) +
                " to " + std::to_string(viewer::Recorder::kMaxFps));
  v.record = opt.record;
  v.record_fps = opt.fps.value_or(10);
  v.at = opt.at;
  v.screenshot = opt.screenshot;
  // A run to a given time goes as fast as it can unless a speed is asked for.
  v.speed = opt.at ? viewer::Speed::max : viewer::Speed::x1;
  if (!opt.speed.empty()) {
    const auto s = viewer::parse_speed(opt.speed);
    if (!s) usage_error("--speed must be 1, 2, 5, 10 or max, not \"" + opt.speed + "\"");
    v.speed = *s;
  }
  return viewer::run_viewer(v);
#else
  (void)opt;
  throw std::runtime_error("this scout was built without the viewer (SCOUT_BUILD_VIEWER=OFF)");
#endif
}

}  // namespace

Subcommand add_view(CLI::App& app) {
  auto opt = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand(
      "view",
      "Watch a config's tests in the viewer (GLFW + OpenGL 3.3). Space pauses, S steps, 1-5 set "
      "the speed, F5 restarts, N goes to the next test, F12 saves a screenshot; right-click for "
      "the menu of overlays and their keys. See docs/viewer.md.");
  cmd->add_option("CONFIG", opt->config, "configuration file (XML)")->required();
  cmd->add_option("--seed", opt->seed, "base seed (default: the config's, else 1)")
      ->transform(decimal(0, UINT64_MAX));
  cmd->add_option("--test", opt->test, "start at test I (0-based)")
      ->transform(decimal(0, io::kMaxTests - 1));
  cmd->add_option("--runtime", opt->runtime, "simulated seconds per test (overrides the config)");
  cmd->add_option("--set", opt->sets,
                  "NAME=VALUE: set a scenario parameter, as a suite's <set> (repeatable; "
                  "docs/config.md)")
      ->take_all()
      ->allow_extra_args(false);
  cmd->add_option("--overlays", opt->overlays,
                  ("overlays shown at start, comma-separated (" + viewer::overlay_names() +
                   "), or all, or none (default: the config's <default> "
                   "and the graph)"));
  cmd->add_option("--speed", opt->speed, "1, 2, 5, 10 or max (default 1; max with --at)");
  cmd->add_option("--at", opt->at,
                  "run to this simulated time, print the frame rate and real-time factor, exit");
  cmd->add_option("--screenshot", opt->screenshot, "with --at: save a PNG of the window to FILE");
  cmd->add_option("--record", opt->record,
                  "write the test's frames, one per 1/fps simulated seconds, to a new or empty "
                  "folder DIR (frame-000000.png, ...) or encode FILE.mp4 with ffmpeg; until --at "
                  "or the test's end");
  cmd->add_option("--fps", opt->fps, "with --record: frames per simulated second (default 10)");
  cmd->add_option("--replay", opt->replay,
                  "play TRACE.jsonl (written by run --trace with this CONFIG) instead of "
                  "simulating: pause, step, speed and a slider to seek");
  return {cmd, [opt] { return view_command(*opt); }};
}

}  // namespace scout::cli
