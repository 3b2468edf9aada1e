#include "core/sim/simulation.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "core/sim/parameters.h"

namespace scout {

std::shared_ptr<const Environment> build_environment(const EnvironmentSpec& spec) {
  std::vector<Polygon> polygons;
  polygons.reserve(spec.obstacles.size());
  for (const ObstacleSpec& o : spec.obstacles) polygons.emplace_back(o.vertices, o.beacon);
  return std::make_shared<const Environment>(spec.origin, spec.width, spec.height,
                                             std::move(polygons), spec.map);
}

std::optional<std::string> start_pose_defect(const Environment& env, const RobotParams& robot,
                                             const Pose& start) {
  const auto corners = footprint(start, robot.width, robot.height);
  for (Vec2 p : corners) {
    if (p.x < env.lower_left().x || p.x > env.upper_right().x || p.y < env.lower_left().y ||
        p.y > env.upper_right().y) {
      return "the robot's footprint at the start pose leaves the environment";
    }
  }
  if (env.overlaps_map(corners)) {
    return "the robot's footprint at the start pose overlaps the map's obstacles";
  }
  const Aabb fb = bounds_of(corners);
  for (std::size_t k = 0; k < env.configured_obstacles(); ++k) {
    const Polygon& o = env.obstacles()[k];
    if (convex_overlaps(corners, fb, o.vertices, o.bounds)) {
      return "the robot's footprint at the start pose overlaps obstacle " + std::to_string(k + 1);
    }
  }
  return std::nullopt;
}

namespace {
/// The spec, after the checks every later member initialiser relies on. The environment is the
/// one built from it, so the start pose is checked without building it again for every test.
std::shared_ptr<const ScenarioSpec> checked(std::shared_ptr<const ScenarioSpec> spec,
                                            const Environment* env) {
  SCOUT_CHECK(spec != nullptr && env != nullptr);
  SCOUT_CHECK(validate(*spec, env).empty());  // the io layer refused anything invalid before
  return spec;
}

std::unique_ptr<Strategy> make_strategy(const ScenarioSpec& spec) {
  const StrategyInfo* info = find_strategy(spec.strategy);
  SCOUT_CHECK(info != nullptr);
  return info->make(resolve_params(*info, spec.strategy_params));
}
}  // namespace

Simulation::Simulation(std::shared_ptr<const ScenarioSpec> spec,
                       std::shared_ptr<const Environment> env, std::uint64_t seed)
    : spec_(checked(std::move(spec), env.get())),
      env_(std::move(env)),
      seed_(seed),
      dt_(1.0 / spec_->step_rate),
      total_steps_(static_cast<std::uint64_t>(
          std::clamp(std::round(spec_->runtime * spec_->step_rate), 1.0, 0x1p53))),
      motion_rng_(seed, Stream::motion),
      strategy_rng_(seed, Stream::strategy),
      sensor_rng_(seed, Stream::sensor),
      strategy_(make_strategy(*spec_)),
      sensor_(std::make_unique<const RotatingBeam>(spec_->detector)),
      sensor_state_(sensor_->start()),
      pose_(spec_->start),
      behaviour_(spec_->robot, spec_->start, spec_->grid),
      stuck_(spec_->start.position, spec_->stuck_distance.value_or(spec_->robot.width),
             static_cast<std::uint64_t>(
                 std::clamp(std::round(spec_->stuck_time * spec_->step_rate), 1.0, 0x1p53))) {
  last_.pose = pose_;
  last_.belief = pose_;
  // Room for the records of a typical run up front (capped: a run of hours grows as it goes).
  behaviour_.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(total_steps_, 1u << 16)));
}

const StepRecord& Simulation::step() {
  const bool bumped = last_.motion.collided;
  StepRecord r;
  r.step = last_.step + 1;
  r.time = static_cast<double>(r.step) * dt_;

  // 1. The strategy decides from its read-only view; the amount is clamped to one step's worth.
  const StrategyView view{spec_->robot, dt_,        last_.step,
                          bumped,       behaviour_, spec_->collision_threshold};
  Command c = strategy_->decide(view, strategy_rng_);
  const bool turn = c.kind == CommandKind::left || c.kind == CommandKind::right;
  const double cap = turn ? view.max_turn() : view.max_move();
  c.amount = std::isfinite(c.amount) ? std::clamp(c.amount, 0.0, cap) : 0.0;
  r.command = c;

  // 2. The robot executes it with noise; a colliding move is undone.
  const Vec2 before = pose_.position;
  r.motion = execute(*env_, spec_->robot, pose_, c, motion_rng_);

  // 3. The sensor measures from the true pose (the single beam: it advances relative to the
  // heading and measures from the true centre).
  beams_.clear();
  sensor_->sense(*env_, pose_, dt_, *sensor_state_, sensor_rng_, beams_);
  if (!beams_.empty()) r.lidar = reading_of(beams_.front());
  r.pose = pose_;

  // 4. The behaviour: belief, beacon fix and smoothing, mapping.
  behaviour_.update(r.step, c, r.motion, beams_, pose_);
  const BeliefRecord& belief = behaviour_.current();
  r.belief = {belief.position, belief.heading};
  r.var_x = belief.var_x;
  r.var_y = belief.var_y;
  r.fix = belief.fix;
  r.completeness = behaviour_.grid().completeness();
  r.accuracy = behaviour_.grid().accuracy();

  // 5. Metrics, the per-second feedback sample when this step reaches a whole second, the stuck
  // check.
  if (r.fix) ++metrics_.fixes;
  metrics_.completeness = r.completeness;
  metrics_.accuracy = r.accuracy;
  const auto second = [&](std::uint64_t k) {
    return static_cast<std::uint64_t>(std::floor(static_cast<double>(k) * dt_ + 1e-9));
  };
  if (const std::uint64_t now = second(r.step);
      now > second(r.step - 1) && now % sample_every_ == 0) {
    samples_.push_back({static_cast<double>(now), r.completeness, r.accuracy});
    if (samples_.size() >= kMaxSamples) {
      // Bounded: keep the samples at multiples of twice the interval, then sample at that.
      sample_every_ *= 2;
      std::erase_if(samples_, [&](const MapSample& m) {
        return static_cast<std::uint64_t>(m.time) % sample_every_ != 0;
      });
    }
  }
  metrics_.steps = r.step;
  metrics_.sim_time = r.time;
  if (r.motion.collided) ++metrics_.collisions;
  metrics_.path_length += length(pose_.position - before);
  if (stuck_.observe(r.step, pose_.position)) {
    metrics_.early_exit = true;
    metrics_.exit_time = r.time;
  }
  last_ = r;
  return last_;
}

}  // namespace scout
