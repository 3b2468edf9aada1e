#include "core/robot/robot.h"

#include <cmath>

namespace scout {

std::string_view command_name(CommandKind kind) {
  switch (kind) {
    case CommandKind::forward:
      return "forward";
    case CommandKind::backward:
      return "backward";
    case CommandKind::left:
      return "left";
    case CommandKind::right:
      return "right";
    case CommandKind::none:
      break;
  }
  return "none";
}

IntendedMotion intended_motion(double heading, const Command& command) {
  const bool move = command.kind == CommandKind::forward || command.kind == CommandKind::backward;
  return intended_motion(move ? direction(heading) : Vec2{}, command);
}

IntendedMotion intended_motion(Vec2 forward, const Command& command) {
  switch (command.kind) {
    case CommandKind::forward:
      return {command.amount * forward, 0.0};
    case CommandKind::backward:
      return {(-command.amount) * forward, 0.0};
    case CommandKind::left:
      return {{}, command.amount};
    case CommandKind::right:
      return {{}, -command.amount};
    case CommandKind::none:
      break;
  }
  return {};
}

std::array<Vec2, 4> footprint(const Pose& pose, double width, double height) {
  return footprint(pose.position, direction(pose.heading), width, height);
}

std::array<Vec2, 4> footprint(Vec2 c, Vec2 f, double width, double height) {
  const Vec2 l{-f.y, f.x};  // left of the heading f
  const Vec2 hf = (0.5 * width) * f, hl = (0.5 * height) * l;
  return {c + hf - hl, c + hf + hl, c - hf + hl, c - hf - hl};
}

namespace {
/// A draw from N(r, η·r): r + √(η·r)·z. The variance is proportional to r, so n moves of r/n
/// have the same distribution as one move of r (docs/overview.md#robot-and-noise).
double noisy(double requested, double eta, Rng& rng) {
  const double z = rng.gaussian();
  return requested + std::sqrt(eta * requested) * z;
}
}  // namespace

Motion execute(const Environment& env, const RobotParams& robot, Pose& pose, Command command,
               Rng& motion) {
  if (command.kind == CommandKind::none) return {};
  const Pose before = pose;
  Motion m;
  m.requested = command.amount;
  Vec2 forward;  // the heading's unit vector after the command
  switch (command.kind) {
    case CommandKind::forward:
    case CommandKind::backward: {
      m.actual = noisy(command.amount, robot.noise, motion);
      const double sign = command.kind == CommandKind::forward ? 1.0 : -1.0;
      forward = direction(pose.heading);
      pose.position = pose.position + (sign * m.actual) * forward;
      break;
    }
    case CommandKind::left:
    case CommandKind::right: {
      // Turn noise is defined on degrees, the user-facing unit, as in the seed.
      const double deg = noisy(radians_to_degrees(command.amount), robot.turn_noise, motion);
      m.actual = degrees_to_radians(deg);
      const double sign = command.kind == CommandKind::left ? 1.0 : -1.0;
      pose.heading = wrap_two_pi(pose.heading + sign * m.actual);
      break;
    }
    case CommandKind::none:
      break;
  }
  if (env.collides(footprint(pose, robot.width, robot.height))) {
    pose = before;
    m.collided = true;
  }
  return m;
}

}  // namespace scout
