#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "core/behaviour/behaviour.h"
#include "core/robot/robot.h"
#include "core/sensor/lidar.h"
#include "core/sensor/rotating_beam.h"
#include "core/sensor/sensor.h"
#include "core/sim/run_record.h"
#include "core/sim/scenario.h"
#include "core/sim/stuck.h"
#include "core/strategy/strategy.h"
#include "core/truth/ate.h"
#include "core/truth/coverage_series.h"
#include "core/truth/map_score.h"
#include "core/truth/truth_grid.h"
#include "core/world/environment.h"

namespace scout {

/// Builds the environment of a validated scenario (obstacles plus walls and ray index).
std::shared_ptr<const Environment> build_environment(const EnvironmentSpec& spec);

/// Why the footprint at `start` is not a free start pose, or nullopt when it is.
std::optional<std::string> start_pose_defect(const Environment& env, const RobotParams& robot,
                                             const Pose& start);

/// The sensor a scenario configures: its lidar when it has one, else the rotating beam.
std::unique_ptr<const Sensor> make_sensor(const ScenarioSpec& spec);

/// The occupancy map's parameters for a scenario (docs/sensors.md): its cell (default minGran),
/// the sensor's maximum range as free range, and the environment's extent grown by half its size
/// on each side as the memory guard.
OccupancyParams occupancy_params(const ScenarioSpec& spec);
/// Whether a run of `spec` builds the occupancy map (docs/sensors.md): with the lidar, an
/// `<occupancy>` element, a strategy that reads it, or build_occupancy.
bool occupancy_wanted(const ScenarioSpec& spec);
/// The occupancy map's two scores over `env`'s extent (docs/truth.md).
OccupancyScore score_occupancy_map(const Environment& env, const OccupancyGrid& map);

/// The ground truth's grid of a validated scenario in `env` (built from spec.environment), before
/// any observation (docs/truth.md). Building it costs a pass over its cells; a batch builds it
/// once per configuration and environment and gives it to every test.
std::shared_ptr<const TruthGrid> build_truth(const ScenarioSpec& spec, const Environment& env);

/// Everything that happened in one step, describing the state after it (the trace's line).
struct StepRecord {
  std::uint64_t step = 0;  ///< 1 for the first step.
  double time = 0.0;       ///< step × dt, seconds.
  Pose pose;               ///< True pose after the step.
  Command command;
  Motion motion;
  LidarReading lidar;  ///< The single beam's reading (the sensor's first beam).
  /// A scanning lidar's scan made this step (the Simulation's beams, valid until its next step);
  /// empty on other steps and for the rotating beam.
  std::span<const Beam> scan;
  ScanGeometry scan_geometry;  ///< The scan's angles, when there is a scan.
  Pose belief;                 ///< Believed pose after the step (the fixed pose on a beacon fix).
  double var_x = 0.0;          ///< Belief variances after the step, units².
  double var_y = 0.0;
  bool fix = false;           ///< The beam hit a beacon: belief fixed and the path smoothed.
  double completeness = 0.0;  ///< The grid's feedback after the step (docs/overview.md#grid).
  double accuracy = 0.0;
  double coverage = 0.0;  ///< Observed / reachable truth cells after the step (docs/truth.md).
};

/// One test: the mutable state of a run (true pose, beam phase, random streams, strategy state,
/// step counter, metrics) over a shared immutable environment. Advanced one fixed step at a time.
class Simulation {
 public:
  /// A test of `spec` in `env` (built from spec.environment) with the given test seed; `truth`
  /// is build_truth(*spec, *env), built here when null.
  Simulation(std::shared_ptr<const ScenarioSpec> spec, std::shared_ptr<const Environment> env,
             std::uint64_t seed, std::shared_ptr<const TruthGrid> truth = nullptr);

  /// Advances one step (docs/overview.md#the-step-loop: decide, execute, detect, record) and
  /// describes it. Given a `command`, the robot executes that instead of the strategy's decision
  /// (the strategy is not asked; its random stream is not drawn from).
  const StepRecord& step(std::optional<Command> command = std::nullopt);
  /// Whether the test is over: the configured runtime simulated, the robot stuck, or the
  /// strategy complete (docs/overview.md#stuck-detection-and-early-exit).
  bool finished() const {
    return metrics_.early_exit || metrics_.complete || last_.step >= total_steps_;
  }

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
  /// The beams to show: the last step's, or for a lidar its latest scan (none before the first).
  std::span<const Beam> shown_beams() const { return lidar_ != nullptr ? last_scan_ : beams_; }
  /// The stuck detector's state (its anchor), for display.
  const StuckDetector& stuck() const { return stuck_; }
  /// Completeness, accuracy and coverage at each whole simulated second
  /// (docs/overview.md#metrics-of-a-run, docs/truth.md); past kMaxSamples of them, every other
  /// one is dropped and the interval doubles (docs/model.md#memory).
  const std::vector<MapSample>& samples() const { return samples_; }
  /// The most map samples kept (≈ 18 simulated hours at one a second).
  static constexpr std::size_t kMaxSamples = std::size_t{1} << 16;
  /// The ground truth's grid: which cells are reachable and which some beam has observed.
  const TruthGrid& truth() const { return truth_; }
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
  const Lidar* lidar_ = nullptr;               ///< sensor_ when it is a lidar.
  std::unique_ptr<SensorState> sensor_state_;  ///< e.g. the beam's phase φ
  std::vector<Beam> beams_;                    ///< The last step's.
  std::vector<Beam> last_scan_;                ///< A lidar's latest scan.
  Pose pose_;
  Behaviour behaviour_;
  StuckDetector stuck_;
  StepRecord last_;
  RunMetrics metrics_;
  std::vector<MapSample> samples_;
  std::uint64_t sample_every_ = 1;  ///< Seconds between samples (doubles at kMaxSamples).
  TruthGrid truth_;
  CoverageSeries coverage_{1.0, false};  ///< Passage times only: samples_ holds the series.
  AteAccumulator ate_;
  // ate_smoothed: the steps whose beliefs are final (up to the last fix) are summed as they
  // become so; the true positions of the later ones wait here, from step pending_first_.
  AteAccumulator ate_smoothed_;
  std::vector<Vec2> pending_truth_;
  std::uint64_t pending_first_ = 1;

  /// Adds the beliefs of steps pending_first_ … up_to, as they stand, to ate_smoothed_.
  void settle_smoothed(std::uint64_t up_to);
  /// The metrics known only at the end: final coverage, passage times, errors, map score.
  void finish_truth();
};

}  // namespace scout
