#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/behaviour/localisation.h"
#include "core/sensor/sensor.h"
#include "core/sim/run_record.h"
#include "core/sim/scenario.h"
#include "core/sim/step_clock.h"
#include "viewer/controls.h"

namespace scout::viewer {

/// One step line of a trace (docs/formats.md#trace), in internal units (radians).
struct TraceStep {
  std::uint64_t step = 0;
  double time = 0.0;
  Pose pose;
  CommandKind command = CommandKind::none;
  Motion motion;
  Pose belief;
  double var_x = 0.0, var_y = 0.0;
  bool fix = false;
  double completeness = 0.0, accuracy = 0.0, coverage = 0.0;
  /// The beams this step measured: a lidar's scan, or the single beam; from pose's position.
  std::vector<Beam> beams;
  bool scan = false;  ///< The line had a `scan`.
};

/// A recorded trace: its header and its steps, 1 … n in order.
struct Trace {
  std::string path;
  std::uint64_t seed = 0;
  double step_rate = 0.0;
  double robot_width = 0.0, robot_height = 0.0, noise = 0.0;
  double environment_width = 0.0, environment_height = 0.0;
  Vec2 origin;  ///< A map world's origin; (0, 0) when the header has none.
  std::vector<TraceStep> steps;
};

/// What a trace of one config can hold, so that reading one takes memory bounded by the config
/// (its runtime and beams), never by the file: at most `steps` step lines, each at most
/// max_line_bytes() long.
struct TraceLimits {
  std::uint64_t steps = 0;  ///< The steps of a run of the config, runtime × step rate.
  std::size_t beams = 1;    ///< Beams per step: the lidar's, or the rotating beam's one.

  static TraceLimits of(const ScenarioSpec& spec);
  /// The longest line a step of `beams` beams can take: the fixed fields' few hundred bytes,
  /// with room to spare, and a range and a beacon index of 17 significant digits per beam.
  std::size_t max_line_bytes() const { return 4096 + 48 * beams; }
};

/// Reads a trace file. Throws io::InputError (`PATH:LINE: what is wrong`) for a file that is not
/// a Scout trace: not JSON, a missing or mistyped field, steps out of order, no step line, or
/// one that the config cannot have recorded because it exceeds `limits` (more steps than its
/// runtime, a line longer than its beams can make).
Trace read_trace(const std::string& path, const TraceLimits& limits);

/// Which test of `spec` (0 … tests − 1) recorded `trace`: its seed is that test's seed, and its
/// header has the spec's step rate, robot and extent. Throws io::InputError at the trace's line 1
/// naming the first difference.
std::uint64_t match_trace(const Trace& trace, const ScenarioSpec& spec, std::uint64_t tests);

/// Plays a trace back as the viewer's SimController plays a run (pause, single step, speed), and
/// seeks to any step, without simulating: what it shows at step k is read from the trace. The
/// belief history (paths and ellipses, smoothed after fixes) is rebuilt from the recorded
/// commands by the core's Localisation, as the run built it; seeking backwards rebuilds it from
/// the start (O(k)).
class ReplayController {
 public:
  /// Plays `trace` of `spec` (its start pose and the robot's noise).
  ReplayController(std::shared_ptr<const Trace> trace, const ScenarioSpec& spec);

  /// One frame that took `real_seconds`: advances by the steps due at the current speed (none
  /// while paused or at the end); Speed::max advances 100 × step_rate steps a real second.
  std::int64_t frame(double real_seconds);
  void toggle_pause() { paused_ = !paused_; }
  void set_paused(bool p) { paused_ = p; }
  bool paused() const { return paused_; }
  /// One step forward, when paused.
  void single_step();
  void set_speed(Speed s) { speed_ = s; }
  Speed speed() const { return speed_; }
  /// Shows the state after step `k` (0: the start), clamped to the trace's last step.
  void seek(std::uint64_t k);

  /// The steps shown: 0 at the start, last() at the end.
  std::uint64_t position() const { return at_; }
  std::uint64_t last() const { return trace_->steps.size(); }
  const Trace& trace() const { return *trace_; }
  /// The step line shown, or nullptr at the start.
  const TraceStep* current() const { return at_ == 0 ? nullptr : &trace_->steps[at_ - 1]; }
  double time() const { return current() ? current()->time : 0.0; }
  Pose pose() const { return current() ? current()->pose : start_; }
  /// The believed pose (the rebuilt history's latest record).
  Pose belief() const;
  /// The true positions from the start to the step shown.
  std::span<const Vec2> true_path() const { return {positions_.data(), at_ + 1}; }
  /// The belief history up to the step shown, smoothed after fixes, as the run held it.
  std::span<const BeliefRecord> records() const { return localisation_.records(); }
  /// The beams to show (Simulation::shown_beams): a lidar's latest scan up to the step shown,
  /// else the step's single beam; none at the start.
  std::span<const Beam> shown_beams() const;
  /// Completeness, accuracy and coverage at each whole simulated second up to the step shown.
  std::span<const MapSample> samples() const;
  const RateMeter& rates() const { return rates_; }

  static constexpr double kMaxSpeed = 100.0;

 private:
  std::shared_ptr<const Trace> trace_;
  Pose start_;
  double eta_;
  bool lidar_;
  std::vector<Vec2> positions_;
  std::vector<MapSample> samples_;
  std::vector<std::uint64_t> sample_step_;  ///< The step of each sample.
  std::uint64_t at_ = 0;
  Localisation localisation_;
  StepClock clock_;
  Speed speed_ = Speed::x1;
  bool paused_ = false;
  RateMeter rates_;

  void advance_to(std::uint64_t k);
};

}  // namespace scout::viewer
