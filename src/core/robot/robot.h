#pragma once

#include <array>
#include <string_view>

#include "core/geometry/vec2.h"
#include "core/random/rng.h"
#include "core/world/environment.h"

namespace scout {

/// Static properties of the robot (docs/overview.md#robot-and-noise), validated by the config
/// loader.
struct RobotParams {
  double width = 2.0;          ///< Footprint extent along the heading (front to back), units.
  double height = 1.5;         ///< Footprint extent across the heading (side to side), units.
  double move_rate = 2.0;      ///< Translation speed, units per second.
  double turn_rate = kPi / 2;  ///< Turning speed, radians per second.
  double noise = 0.05;         ///< η for translations: executed ~ N(r, η·r), r in units.
  double turn_noise = 0.05;  ///< η for turns: executed ~ N(a, η·a), a in degrees (as the seed).
};

/// What a strategy asks the robot to do in one step.
enum class CommandKind { none, forward, backward, left, right };

/// The user-facing name of a command kind ("forward", …), as in the trace.
std::string_view command_name(CommandKind kind);

/// Whether `kind` turns the robot on the spot.
constexpr bool is_turn(CommandKind kind) {
  return kind == CommandKind::left || kind == CommandKind::right;
}

/// The kind that undoes `kind` (eq. 4.4's ¬move): forward ↔ backward, left ↔ right.
constexpr CommandKind inverse(CommandKind kind) {
  switch (kind) {
    case CommandKind::forward:
      return CommandKind::backward;
    case CommandKind::backward:
      return CommandKind::forward;
    case CommandKind::left:
      return CommandKind::right;
    case CommandKind::right:
      return CommandKind::left;
    case CommandKind::none:
      break;
  }
  return CommandKind::none;
}

/// One command: a kind and a non-negative requested amount (units for moves, radians for turns).
struct Command {
  CommandKind kind = CommandKind::none;
  double amount = 0.0;

  static Command none() { return {}; }
  static Command forward(double d) { return {CommandKind::forward, d}; }
  static Command backward(double d) { return {CommandKind::backward, d}; }
  static Command left(double a) { return {CommandKind::left, a}; }
  static Command right(double a) { return {CommandKind::right, a}; }
};

/// What executing a command did.
struct Motion {
  double requested = 0.0;  ///< As asked (units, or radians for turns).
  double actual = 0.0;     ///< The noisy executed amount, even when the move was undone.
  bool collided = false;   ///< The move overlapped an obstacle and was undone exactly.
};

/// What a command does when executed exactly as requested (no noise, no collision): the robot's
/// own model of its motion, used by dead reckoning and by the collision query.
struct IntendedMotion {
  Vec2 displacement;  ///< Along the heading, units (zero for turns).
  double turn = 0.0;  ///< Change of heading, radians (+ left, − right).
};
IntendedMotion intended_motion(double heading, const Command& command);
/// The same, given the heading's unit vector (so a caller that has it needs no sin/cos).
IntendedMotion intended_motion(Vec2 forward, const Command& command);

/// The four corners, counter-clockwise, of the footprint at `pose`: `width` along the heading,
/// `height` across it, centred on the position. Corner 0 is front-right.
std::array<Vec2, 4> footprint(const Pose& pose, double width, double height);
/// The same, given the heading's unit vector (so a caller that has it needs no sin/cos).
std::array<Vec2, 4> footprint(Vec2 position, Vec2 forward, double width, double height);

/// Executes `command` from `pose` (updated in place): draws the executed amount from
/// N(r, η·r) with one Gaussian from `motion` (drawn for every command except none), moves or
/// turns, and restores the previous pose exactly if the footprint then collides.
Motion execute(const Environment& env, const RobotParams& robot, Pose& pose, Command command,
               Rng& motion);

}  // namespace scout
