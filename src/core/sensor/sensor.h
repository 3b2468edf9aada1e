#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/geometry/vec2.h"
#include "core/random/rng.h"
#include "core/world/environment.h"

namespace scout {

/// One beam a sensor cast in a step (docs/model.md, "Sensors").
struct Beam {
  Vec2 origin;                  ///< Where it starts: the robot's true centre.
  double angle = 0.0;           ///< True absolute angle, radians in [0, 2π).
  double bearing = 0.0;         ///< Its angle relative to the true heading, radians in [0, 2π):
                                ///< what the robot knows of where its beam pointed.
  std::optional<double> range;  ///< Measured distance; nullopt when nothing was in range.
  bool beacon = false;          ///< The nearest hit belongs to a beacon.
  /// How far the beam truly went: the exact distance to its hit, or its maximum range when it
  /// hit nothing (the segment the ground truth observes, docs/truth.md).
  double reach = 0.0;
  /// The unit vector the beam was cast along, as its sensor computed it: (cos, sin) of `angle`
  /// within a few units in the last place (docs/sensors.md); the truth observes along it.
  Vec2 direction;
};

/// The mutable part of a sensor in one run (e.g. the single beam's phase φ), kept in the run's
/// state; each sensor derives its own from this.
class SensorState {
 public:
  virtual ~SensorState() = default;
};

/// A range sensor on the robot, configured once and immutable: at each step it casts zero or
/// more beams from the true pose, with its own random stream, and keeps whatever changes from
/// step to step in its SensorState. The rotating single beam (core/sensor/rotating_beam.h) is
/// the thesis's; a scanning lidar (N beams every 1/rate s) is another.
class Sensor {
 public:
  virtual ~Sensor() = default;
  /// The state at the start of a run.
  virtual std::unique_ptr<SensorState> start() const = 0;
  /// One step of `dt` seconds ending at the true pose `truth`: appends this step's beams to
  /// `out` in beam order. `state` must come from this sensor's start(); noise, if any, is drawn
  /// from `random` (the run's sensor stream).
  virtual void sense(const Environment& env, const Pose& truth, double dt, SensorState& state,
                     Rng& random, std::vector<Beam>& out) const = 0;
};

}  // namespace scout
