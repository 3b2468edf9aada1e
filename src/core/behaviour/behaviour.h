#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/behaviour/localisation.h"
#include "core/grid/grid.h"
#include "core/robot/robot.h"
#include "core/sensor/rotating_beam.h"
#include "core/sensor/sensor.h"

namespace scout {

/// One sample of the map's feedback (docs/overview.md#metrics-of-a-run), taken once per simulated
/// second.
struct MapSample {
  double time = 0.0;  ///< Seconds.
  double completeness = 0.0;
  double accuracy = 0.0;
};

/// The robot's mind (docs/overview.md#localisation, thesis 3.4): its belief about where it is and
/// the grid map it builds from its measurements, kept consistent with each other through beacon
/// fixes.
class Behaviour {
 public:
  Behaviour(const RobotParams& robot, const Pose& start, const GridParams& grid);

  /// Step 4 of the loop (docs/model.md), from the step's beams in beam order: dead reckoning for
  /// the executed command; if a beam hit a beacon, the fix (belief := `truth`, the seed's
  /// simplification) and backward smoothing, with the smoothed records' points re-derived and
  /// remapped; then the beam's range, if any, mapped as the new measured point. A record holds
  /// one measurement, so at most one beam a step for now (the rotating beam's one).
  void update(std::uint64_t step, const Command& command, const Motion& motion,
              std::span<const Beam> beams, const Pose& truth);
  /// The same for the single beam's reading, `beam_phase` relative to the heading.
  void update(std::uint64_t step, const Command& command, const Motion& motion,
              const LidarReading& lidar, double beam_phase, const Pose& truth);

  /// The believed pose now.
  Pose belief() const;
  const BeliefRecord& current() const { return localisation_.current(); }
  const Localisation& localisation() const { return localisation_; }
  const GridModel& grid() const { return grid_; }

  /// The collision query (docs/overview.md#collision-query, eqs. 3.12–3.13) for a move from the
  /// believed pose: min(1, Σ p over the cells the footprint would newly cover). 0 for `none`.
  double collision(const Command& move) const;

  /// Reserves room for `steps` more steps of records.
  void reserve(std::size_t steps) {
    localisation_.reserve(steps);
    point_of_record_.reserve(point_of_record_.size() + steps);
  }

  /// The grid point id of each kept record's measurement (nullopt where there was none, or the
  /// grid was full), parallel to localisation().records().
  const std::vector<std::optional<std::size_t>>& point_ids() const { return point_of_record_; }
  /// The step of each grid point, by id.
  const std::vector<std::uint64_t>& point_steps() const { return point_steps_; }

 private:
  RobotParams robot_;
  Localisation localisation_;
  GridModel grid_;
  std::vector<std::optional<std::size_t>> point_of_record_;
  std::vector<std::uint64_t> point_steps_;
  std::vector<PointUpdate> updates_;  ///< Scratch for smoothing.
};

}  // namespace scout
