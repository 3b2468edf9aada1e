#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "core/behaviour/behaviour.h"
#include "core/robot/robot.h"
#include "core/sensor/rotating_beam.h"
#include "core/sensor/sensor.h"
#include "core/sim/run_record.h"
#include "core/sim/scenario.h"
#include "core/sim/stuck.h"
#include "core/strategy/strategy.h"
#include "core/world/environment.h"

namespace scout {

/// Builds the environment of a validated scenario (obstacles plus walls and ray index).
std::shared_ptr<const Environment> build_environment(const EnvironmentSpec& spec);

/// Why the footprint at `start` is not a free start pose, or nullopt when it is.
std::optional<std::string> start_pose_defect(const Environment& env, const RobotParams& robot,
                                             const Pose& start);

/// Everything that happened in one step, describing the state after it (the trace's line).
struct StepRecord {
  std::uint64_t step = 0;  ///< 1 for the first step.
  double time = 0.0;       ///< step × dt, seconds.
  Pose pose;               ///< True pose after the step.
  Command command;
  Motion motion;
  LidarReading lidar;  ///< The single beam's reading (the sensor's first beam).
  Pose belief;         ///< Believed pose after the step (the fixed pose on a beacon fix).
  double var_x = 0.0;  ///< Belief variances after the step, units².
  double var_y = 0.0;
  bool fix = false;           ///< The beam hit a beacon: belief fixed and the path smoothed.
  double completeness = 0.0;  ///< The grid's feedback after the step (docs/overview.md#grid).
  double accuracy = 0.0;
};

/// One test: the mutable state of a run (true pose, beam phase, random streams, strategy state,
/// step counter, metrics) over a shared immutable environment. Advanced one fixed step at a time.
class Simulation {
 public:
  /// A test of `spec` in `env` (built from spec.environment) with the given test seed.
  Simulation(std::shared_ptr<const ScenarioSpec> spec, std::shared_ptr<const Environment> env,
             std::uint64_t seed);

  /// Advances one step (docs/overview.md#the-step-loop: decide, execute, detect, record) and
  /// describes it.
  const StepRecord& step();
  /// Whether the test is over: the configured runtime simulated, or the robot stuck.
  bool finished() const { return metrics_.early_exit || last_.step >= total_steps_; }

  std::uint64_t seed() const { return seed_; }
  std::uint64_t total_steps() const { return total_steps_; }
  double dt() const { return dt_; }
  const Pose& pose() const { return pose_; }
  const StepRecord& last() const { return last_; }
  const RunMetrics& metrics() const { return metrics_; }
  const Environment& environment() const { return *env_; }
  const Behaviour& behaviour() const { return behaviour_; }
  /// The strategy, to draw it and show its status (read-only).
  const Strategy& strategy() const { return *strategy_; }
  /// The sensor, configured from the spec (read-only).
  const Sensor& sensor() const { return *sensor_; }
  /// The beams the sensor cast in the last step, in beam order (none before the first).
  std::span<const Beam> beams() const { return beams_; }
  /// The stuck detector's state (its anchor), for display.
  const StuckDetector& stuck() const { return stuck_; }
  /// Completeness and accuracy at each whole simulated second (docs/overview.md#metrics-of-a-run);
  /// past kMaxSamples of them, every other one is dropped and the interval doubles
  /// (docs/model.md#memory).
  const std::vector<MapSample>& samples() const { return samples_; }
  /// The most map samples kept (≈ 18 simulated hours at one a second).
  static constexpr std::size_t kMaxSamples = std::size_t{1} << 16;
  const ScenarioSpec& spec() const { return *spec_; }

 private:
  std::shared_ptr<const ScenarioSpec> spec_;
  std::shared_ptr<const Environment> env_;
  std::uint64_t seed_;
  double dt_;
  std::uint64_t total_steps_;
  Rng motion_rng_;
  Rng strategy_rng_;
  Rng sensor_rng_;
  std::unique_ptr<Strategy> strategy_;
  std::unique_ptr<const Sensor> sensor_;
  std::unique_ptr<SensorState> sensor_state_;  ///< e.g. the beam's phase φ
  std::vector<Beam> beams_;                    ///< The last step's.
  Pose pose_;
  Behaviour behaviour_;
  StuckDetector stuck_;
  StepRecord last_;
  RunMetrics metrics_;
  std::vector<MapSample> samples_;
  std::uint64_t sample_every_ = 1;  ///< Seconds between samples (doubles at kMaxSamples).
};

}  // namespace scout
