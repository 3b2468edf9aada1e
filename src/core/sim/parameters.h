#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/sim/scenario.h"

namespace scout {

class Environment;

/// The largest magnitude of any length, rate, noise or coordinate a scenario may hold: it keeps
/// every later computation finite (docs/config.md).
inline constexpr double kMaxMagnitude = 1e6;

/// How a parameter's written value (user units) maps to the ScenarioSpec's (internal units).
enum class Conversion {
  none,     ///< Stored as written.
  degrees,  ///< Written in degrees (or degrees per second), stored in radians.
  heading,  ///< Written in degrees, stored in radians wrapped into [0, 2π).
};

/// One scenario parameter: everything the config loader, a suite's <set>, the CLI's --set, the
/// batch's configuration identity, the trace header and validate() need to know about it. A new
/// parameter is one entry of parameters() (docs/config.md, "How to add a parameter").
struct Parameter {
  std::string_view name;      ///< As in a suite's <set name=…> and `--set NAME=VALUE`.
  std::string_view location;  ///< Where a config writes it, e.g. "<robot> width".
  std::string_view unit;      ///< The written unit, e.g. "units/s", "°"; empty when unitless.
  Conversion conversion = Conversion::none;
  double lo = 0.0;       ///< Lower bound, in user units.
  double hi = 0.0;       ///< Upper bound (inclusive), in user units.
  bool lo_open = false;  ///< The lower bound itself is refused.
  /// The value when a config does not give it (internal units); nullopt when the config must
  /// give it, or when its absence means a rule (`unset` says which).
  std::optional<double> default_value;
  /// What an absent value means when it is not a number, e.g. "robot.width"; empty otherwise.
  std::string_view unset;
  /// Its key in the batch's configuration identity (docs/evaluation.md).
  std::string_view identity;
  /// True for the parameters the identity listed before this table existed: they are always
  /// written. Others are written only when they differ from their default, so that adding a
  /// parameter leaves every existing results database's identity unchanged.
  bool original_identity = false;
  /// Its key in the trace header ("step_rate", "robot.width"); empty when not in the header.
  std::string_view trace;
  /// The value (internal units), or nullopt when unset (see `unset`).
  std::optional<double> (*get)(const ScenarioSpec&) = nullptr;
  /// Stores a value (internal units), without the cross-parameter rules of apply().
  void (*set)(ScenarioSpec&, double) = nullptr;
  std::string_view doc;  ///< One line for docs/config.md.
};

/// Every scenario parameter, in the order of the batch's configuration identity.
std::span<const Parameter> parameters();

/// The parameter named `name` (as in <set>), or nullptr.
const Parameter* find_parameter(std::string_view name);

/// The parameters' names, comma-separated, for messages.
std::string parameter_list();

/// A number as messages show it: integers without a fraction, others in shortest form.
std::string format_number(double v);

/// What a number in [lo, hi] (`lo_open`: > lo) must be, e.g. "a finite number > 0 and ≤ 1000000";
/// "a finite number between -X and X" for a closed interval symmetric about 0.
std::string range_expectation(double lo, bool lo_open, double hi);

/// What a written value of `p` must be, e.g. "a finite number > 0 and ≤ 1000000".
std::string expectation(const Parameter& p);

/// Whether a written value (user units, finite) lies within `p`'s bounds.
bool within_bounds(const Parameter& p, double user_value);

/// "must be EXPECTATION, got "SHOWN"": the one message for a value of `p` that is out of bounds
/// or not a number, whichever way it entered (`shown` is the value as written).
std::string bounds_message(const Parameter& p, std::string_view shown);

/// `user_value` converted to internal units.
double to_internal(const Parameter& p, double user_value);

/// `internal_value` converted to user units.
double to_user(const Parameter& p, double internal_value);

/// Sets `p` from a written value (user units), keeping the one cross-parameter rule: turnNoise
/// follows noise unless the two were set apart.
void apply(ScenarioSpec& spec, const Parameter& p, double user_value);

/// One thing wrong with a scenario.
struct ParameterDefect {
  const Parameter* parameter = nullptr;  ///< The parameter it is about.
  /// "must be …, got …" (to follow the parameter's label), or a whole sentence (`sentence`).
  std::string message;
  bool sentence = false;     ///< `message` stands alone (e.g. the start pose overlaps an obstacle).
  bool environment = false;  ///< It comes of the environment (the grid's cell cap, the start).

  /// The message with the parameter labelled as `label` (e.g. "<noise>", "robot.noise").
  std::string describe(std::string_view label) const;
};

/// Everything wrong with `spec`'s parameters: each bound, then the relations between them
/// (minGran ≤ startGran, the grid's cell cap over the environment, the start pose free). Empty
/// when the scenario is valid. Relations are checked only when every bound holds. The start pose
/// is checked in `built` when given (spec.environment already built), else in a fresh build.
std::vector<ParameterDefect> validate(const ScenarioSpec& spec, const Environment* built = nullptr);

}  // namespace scout
