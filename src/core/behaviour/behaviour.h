#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/behaviour/localisation.h"
#include "core/grid/grid.h"
#include "core/occupancy/occupancy.h"
#include "core/robot/robot.h"
#include "core/sensor/rotating_beam.h"
#include "core/sensor/sensor.h"

namespace scout {

/// The robot's mind (docs/overview.md#localisation, thesis 3.4): its belief about where it is and
/// the grid map it builds from its measurements, kept consistent with each other through beacon
/// fixes.
class Behaviour {
 public:
  /// The occupancy map is built with `occupancy` (docs/sensors.md); nullopt: not built (it
  /// stays empty, every cell unknown).
  Behaviour(const RobotParams& robot, const Pose& start, const GridParams& grid,
            const std::optional<OccupancyParams>& occupancy);
  /// With an occupancy map of the grid's minGran cells over [−10⁴, 10⁴]², no free range.
  Behaviour(const RobotParams& robot, const Pose& start, const GridParams& grid);

  /// Step 4 of the loop (docs/model.md), from the step's beams in beam order: dead reckoning for
  /// the executed command; if any beam hit a beacon, the fix (belief := `truth`, the seed's
  /// simplification) and backward smoothing, with the smoothed records' points re-derived and
  /// remapped; then every beam's range mapped as a new measured point of this step's record
  /// (one beam: the record's own measurement; a scan: its ranges along the believed heading
  /// plus each beam's bearing), and every beam entered in the occupancy map from the belief.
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
  /// The log-odds occupancy map built from the believed poses (docs/sensors.md); empty when
  /// not built.
  const OccupancyGrid& occupancy() const { return occupancy_; }
  /// Whether the occupancy map is built.
  bool builds_occupancy() const { return builds_occupancy_; }

  /// The collision query (docs/overview.md#collision-query, eqs. 3.12–3.13) for a move from the
  /// believed pose: min(1, Σ p over the cells the footprint would newly cover). 0 for `none`.
  double collision(const Command& move) const;

  /// Reserves room for `steps` more steps of records.
  void reserve(std::size_t steps) {
    localisation_.reserve(steps);
    first_point_.reserve(first_point_.size() + steps);
  }

  /// The grid point ids of record k's measurements are [first_points()[k],
  /// first_points()[k + 1]) (ids follow the records' order); one entry per record, plus one.
  std::span<const std::size_t> first_points() const { return first_point_; }
  /// The step of each grid point, by id.
  const std::vector<std::uint64_t>& point_steps() const { return point_steps_; }

 private:
  /// A scan beam's measurement, for re-deriving its point after smoothing.
  struct ScanReading {
    double range = 0.0;
    double bearing = 0.0;
  };

  RobotParams robot_;
  Localisation localisation_;
  GridModel grid_;
  OccupancyGrid occupancy_;
  bool builds_occupancy_;
  std::vector<std::size_t> first_point_;  ///< Per record, its first point id; then the count.
  /// Per point id of a scan record, its reading (points of single-beam records: unused).
  std::vector<ScanReading> readings_;
  std::vector<std::uint64_t> point_steps_;  ///< Per point id, its step.
  std::vector<PointUpdate> updates_;        ///< Scratch for smoothing.
  // Scratch for a scan: its points, their readings and which were mapped.
  std::vector<Vec2> scan_means_;
  std::vector<ScanReading> scan_readings_;
  std::vector<std::uint8_t> scan_mapped_;

  /// The point of a scan reading from record r's belief.
  static Vec2 scan_point(const BeliefRecord& r, const ScanReading& s) {
    return r.position + s.range * direction(wrap_two_pi(r.heading + s.bearing));
  }
};

}  // namespace scout
