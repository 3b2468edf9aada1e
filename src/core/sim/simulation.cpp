#include "core/sim/simulation.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "core/sim/parameters.h"
#include "core/truth/map_score.h"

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

double truth_cell_of(const ScenarioSpec& spec) {
  if (spec.truth_cell) return *spec.truth_cell;
  if (spec.environment.map) return spec.environment.map->resolution;
  return kDefaultTruthCell;
}

std::shared_ptr<const TruthGrid> build_truth(const ScenarioSpec& spec, const Environment& env) {
  return std::make_shared<const TruthGrid>(env, env.lower_left(), env.width(), env.height(),
                                           truth_cell_of(spec), spec.start.position);
}

std::unique_ptr<const Sensor> make_sensor(const ScenarioSpec& spec) {
  if (!spec.lidar_beams) return std::make_unique<const RotatingBeam>(spec.detector);
  LidarParams p = spec.lidar;
  p.beams = static_cast<int>(*spec.lidar_beams);
  return std::make_unique<const Lidar>(p);
}

OccupancyParams occupancy_params(const ScenarioSpec& spec) {
  OccupancyParams p;
  p.cell = spec.occupancy_cell.value_or(spec.grid.min_gran);
  p.free_range = spec.lidar_beams ? spec.lidar.max_range : spec.detector.max_range;
  const EnvironmentSpec& e = spec.environment;
  p.limit_min = {e.origin.x - 0.5 * e.width, e.origin.y - 0.5 * e.height};
  p.limit_max = {e.origin.x + 1.5 * e.width, e.origin.y + 1.5 * e.height};
  return p;
}

bool occupancy_wanted(const ScenarioSpec& spec) {
  if (spec.lidar_beams || spec.occupancy_cell || spec.build_occupancy) return true;
  const StrategyInfo* info = find_strategy(spec.strategy);
  return info != nullptr && info->needs_occupancy;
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
                       std::shared_ptr<const Environment> env, std::uint64_t seed,
                       std::shared_ptr<const TruthGrid> truth)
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
      sensor_(make_sensor(*spec_)),
      lidar_(dynamic_cast<const Lidar*>(sensor_.get())),
      sensor_state_(sensor_->start()),
      pose_(spec_->start),
      behaviour_(spec_->robot, spec_->start, spec_->grid,
                 occupancy_wanted(*spec_) ? std::optional(occupancy_params(*spec_)) : std::nullopt),
      stuck_(spec_->start.position, spec_->stuck_distance.value_or(spec_->robot.width),
             static_cast<std::uint64_t>(
                 std::clamp(std::round(spec_->stuck_time * spec_->step_rate), 1.0, 0x1p53))),
      truth_(truth ? *truth : *build_truth(*spec_, *env_)) {
  SCOUT_CHECK(truth_.observed_count() == 0);
  last_.pose = pose_;
  last_.belief = pose_;
  // Room for the records of a typical run up front (capped: a run of hours grows as it goes).
  behaviour_.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(total_steps_, 1u << 16)));
}

const StepRecord& Simulation::step(std::optional<Command> command) {
  const bool bumped = last_.motion.collided;
  StepRecord r;
  r.step = last_.step + 1;
  r.time = static_cast<double>(r.step) * dt_;

  // 1. The strategy decides from its read-only view (unless the caller gave the command); the
  // amount is clamped to one step's worth.
  const StrategyView view{spec_->robot, dt_,        last_.step,
                          bumped,       behaviour_, spec_->collision_threshold};
  Command c = command ? *command : strategy_->decide(view, strategy_rng_);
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
  if (lidar_ != nullptr && !beams_.empty()) {
    last_scan_ = beams_;
    r.scan = beams_;
    r.scan_geometry = lidar_->geometry();
  }
  r.pose = pose_;
  for (const Beam& b : beams_) {
    // An unlimited beam always hits (the walls): its reach is finite.
    if (std::isfinite(b.reach)) truth_.observe(b.origin, b.origin + b.reach * b.direction);
  }
  r.coverage = truth_.coverage();

  // 4. The behaviour: belief, beacon fix and smoothing, mapping.
  // The localisation keeps a bounded history (docs/model.md#memory): a belief about to leave it
  // is as final as it will get, so it is settled into ate_smoothed first.
  if (pending_truth_.size() >= Localisation::kMaxRecords) {
    settle_smoothed(pending_first_ + (pending_truth_.size() - Localisation::kMaxRecords));
  }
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
  ate_.add(r.belief.position, pose_.position);
  pending_truth_.push_back(pose_.position);
  if (r.fix) settle_smoothed(r.step);  // the fix makes every belief up to it final
  coverage_.record(r.time, truth_.observed_count(), truth_.reachable_count());

  if (r.fix) ++metrics_.fixes;
  metrics_.completeness = r.completeness;
  metrics_.accuracy = r.accuracy;
  const auto second = [&](std::uint64_t k) {
    return static_cast<std::uint64_t>(std::floor(static_cast<double>(k) * dt_ + 1e-9));
  };
  if (const std::uint64_t now = second(r.step);
      now > second(r.step - 1) && now % sample_every_ == 0) {
    samples_.push_back({static_cast<double>(now), r.completeness, r.accuracy, r.coverage});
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
  } else if (!command && strategy_->complete()) {
    metrics_.complete = true;  // the strategy has nothing left to explore: the test ends
  }
  last_ = r;
  if (finished()) finish_truth();
  return last_;
}

void Simulation::settle_smoothed(std::uint64_t up_to) {
  const std::span<const BeliefRecord> records = behaviour_.localisation().records();
  // Records are one per step, contiguous: the record of step s is at s − records.front().step.
  const std::uint64_t base = records.front().step;
  for (std::uint64_t s = pending_first_; s <= up_to; ++s) {
    ate_smoothed_.add(records[s - base].position, pending_truth_[s - pending_first_]);
  }
  pending_truth_.erase(
      pending_truth_.begin(),
      pending_truth_.begin() + static_cast<std::ptrdiff_t>(up_to + 1 - pending_first_));
  pending_first_ = up_to + 1;
}

void Simulation::finish_truth() {
  settle_smoothed(last_.step);
  metrics_.coverage = truth_.coverage();
  metrics_.t50 = coverage_.t50();
  metrics_.t90 = coverage_.t90();
  metrics_.t99 = coverage_.t99();
  metrics_.ate = ate_.rms();
  metrics_.ate_smoothed = ate_smoothed_.rms();
  const GridModel& grid = behaviour_.grid();
  std::vector<double> p;
  grid.copy_values(p);
  const MapView view{{grid.i0() * grid.cell_size(), grid.j0() * grid.cell_size()},
                     grid.cell_size(),
                     grid.columns(),
                     grid.rows(),
                     p};
  const MapScore score = score_map(*env_, env_->lower_left(), env_->width(), env_->height(), view,
                                   spec_->map_threshold);
  metrics_.map_f1 = score.f1;
  metrics_.map_precision = score.precision;
  metrics_.map_recall = score.recall;
  if (behaviour_.builds_occupancy()) {
    const OccupancyScore o = score_occupancy_map(*env_, behaviour_.occupancy());
    metrics_.occupancy_f1 = o.occupied.f1;
    metrics_.free_f1 = o.free.f1;
  }
}

OccupancyScore score_occupancy_map(const Environment& env, const OccupancyGrid& map) {
  // The lattice cells over the environment's extent, a cell of margin on each side (cells
  // beyond the extent are not scored; cells outside the map's storage are unknown).
  const double c = map.cell_size();
  const Vec2 a = map.anchor();
  const Vec2 lo = env.lower_left();
  const auto first = [&](double v, double anchor) {
    return static_cast<int>(std::floor((v - anchor) / c)) - 1;
  };
  const int i0 = first(lo.x, a.x), j0 = first(lo.y, a.y);
  const int i1 = first(lo.x + env.width(), a.x) + 3, j1 = first(lo.y + env.height(), a.y) + 3;
  std::vector<CellClass> classes;
  map.copy_classes(i0, j0, i1 - i0, j1 - j0, classes);
  std::vector<std::uint8_t> values(classes.size());
  std::transform(classes.begin(), classes.end(), values.begin(),
                 [](CellClass k) { return static_cast<std::uint8_t>(k); });
  const OccupancyView view{{a.x + static_cast<double>(i0) * c, a.y + static_cast<double>(j0) * c},
                           c,
                           i1 - i0,
                           j1 - j0,
                           values};
  return score_occupancy(env, lo, env.width(), env.height(), view);
}

}  // namespace scout
