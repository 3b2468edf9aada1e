#include "core/strategy/wall_following.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/behaviour/behaviour.h"
#include "core/strategy/escape.h"
#include "core/strategy/spin.h"

namespace scout {

void sense_wall(const GridModel& grid, const Pose& belief, double width, double height,
                double max_t, std::vector<CellVisit>& scratch, WallSensor& out) {
  const Vec2 f = direction(belief.heading);
  const Vec2 corner = footprint(belief.position, f, width, height)[0];  // front-right: P
  // θ − 45°: the heading's unit vector turned clockwise by 45° (eq. 4.1's line).
  const double h = std::sqrt(0.5);
  walk_cells(corner, {(f.x + f.y) * h, (f.y - f.x) * h}, grid.cell_size(), max_t, scratch);
  const double g = grid.cell_size();
  const auto distance_squared = [&](CellIndex c) {
    const Vec2 d = Vec2{(c.i + 0.5) * g, (c.j + 0.5) * g} - belief.position;
    return dot(d, d);
  };
  // Eqs. 4.2–4.3: the nearest cell centre with p ≠ 0, measured from the robot's centre r.
  double best = std::numeric_limits<double>::infinity();
  for (const CellVisit& v : scratch) {
    if (grid.value(v.cell.i, v.cell.j) != 0.0) best = std::min(best, distance_squared(v.cell));
  }
  out.tracker.clear();
  if (best == std::numeric_limits<double>::infinity()) {
    out.distance.reset();
    for (const CellVisit& v : scratch) out.tracker.push_back(v.cell);
    return;
  }
  out.distance = std::sqrt(best);
  // The display set: the walked cells no farther than the nearest non-zero one.
  for (const CellVisit& v : scratch) {
    if (distance_squared(v.cell) <= best) out.tracker.push_back(v.cell);
  }
}

namespace {

/// Keeps a wall on its right between `near` and `far` robot widths (thesis 4.1).
class WallFollowing final : public Strategy {
 public:
  explicit WallFollowing(const StrategyParams& p)
      : near_(p.at("near")),
        far_(p.at("far")),
        look_ahead_(p.at("lookAhead")),
        search_(degrees_to_radians(p.at("searchTurn"))),
        spin_(degrees_to_radians(p.at("spinLimit"))) {}

  Command decide(const StrategyView& view, Rng& random) override {
    const double w = view.robot.width;
    const Pose belief = view.behaviour.belief();
    const GridModel& grid = view.behaviour.grid();
    if (!view.bumped && last_.kind != CommandKind::none) moved_ = last_.kind;

    // A non-zero cell whose centre is within far·w of r is met by the ray before
    // t = |P − r| + far·w + g (a cell's points are within g/√2 of its centre).
    const double corner = 0.5 * std::sqrt(w * w + view.robot.height * view.robot.height);
    sense_wall(grid, belief, w, view.robot.height, corner + far_ * w + grid.cell_size(), visits_,
               wall_);
    const double d = wall_.distance.value_or(std::numeric_limits<double>::infinity());
    const double ahead = view.behaviour.collision(Command::forward(look_ahead_));

    // The band of 4.1.1: away below near·w, towards above far·w (while the wall was lost only
    // recently: at most `searchTurn` of turning), otherwise forwards.
    CommandKind want = CommandKind::forward;
    if (free_run_ > 0.0) {
      // Spinning in a blurred map (SpinDetector): straight on for a robot width.
    } else if (d < near_ * w) {
      want = CommandKind::left;
      following_ = true;
      searched_ = 0.0;
    } else if (d <= far_ * w) {
      following_ = true;
      searched_ = 0.0;
    } else if (following_ && searched_ < search_) {
      want = CommandKind::right;
    } else {
      following_ = false;  // no wall nearby: straight on until one comes into the band
    }
    // Arcs: a turn is followed by a forward move. Eq. 4.4: never undo the previous move.
    if (is_turn(want) && is_turn(moved_)) want = CommandKind::forward;
    if (want == inverse(moved_)) want = CommandKind::forward;

    Command c;
    if (view.bumped && is_turn(last_.kind)) {
      // The turn could not be made (a rectangle against a wall): try another direction not yet
      // tried for this move, never the inverse of the last move made.
      escape_.undone(last_.kind);
      const CommandKind k = escape_.pick(
          {CommandKind::forward, CommandKind::backward, CommandKind::left, CommandKind::right},
          random, inverse(moved_));
      c = {k, is_turn(k) ? view.max_turn() : view.max_move()};
      reason_ = "escaping";
    } else {
      escape_.reset();
      const bool bumped_ahead = view.bumped && last_.kind == CommandKind::forward;
      if (bumped_ahead) free_run_ = 0.0;
      if (spin_turn_.amount > 0.0) {
        // After a spin: to the clearest heading the spin saw, then a free run.
        want = spin_turn_.kind;
        reason_ = "turning to the clearest heading";
      } else if (want == CommandKind::forward &&
                 (bumped_ahead || (free_run_ <= 0.0 && ahead > view.collision_threshold))) {
        // 4.1.2: forwards is skipped and the robot keeps turning (left by default, away from
        // the wall on its right).
        want = is_turn(moved_) ? moved_ : CommandKind::left;
        reason_ = "blocked ahead";
      } else {
        reason_ = want == CommandKind::left    ? "too close"
                  : want == CommandKind::right ? "too far"
                  : following_                 ? "in the band"
                                               : "seeking a wall";
      }
      // Eq. 4.4 once more: forwards right after a backward escape would undo it; turn instead.
      if (want == inverse(moved_)) want = CommandKind::left;
      c = {want, is_turn(want) ? view.max_turn() : view.max_move()};
      if (want == spin_turn_.kind && spin_turn_.amount > 0.0) {
        c.amount = std::min(c.amount, spin_turn_.amount);
        spin_turn_.amount = c.amount == spin_turn_.amount ? 0.0 : spin_turn_.amount - c.amount;
      }
    }
    if (c.kind == CommandKind::right) searched_ += c.amount;
    if (c.kind == CommandKind::forward) free_run_ = std::max(0.0, free_run_ - c.amount);
    if (spin_.turned(view, c, ahead)) {
      const double after = belief.heading + (c.kind == CommandKind::left    ? c.amount
                                             : c.kind == CommandKind::right ? -c.amount
                                                                            : 0.0);
      // Round the way it was turning, if it was (eq. 4.4), else the short way.
      spin_turn_ = turn_towards(after, spin_.clearest_heading(), is_turn(c.kind) ? c.kind : moved_);
      free_run_ = kFreeRunWidths * w;
    }
    tracker_cell_ = grid.cell_size();
    last_ = c;
    return c;
  }

  void draw(DebugDraw& draw, const Behaviour&, LayerSet layers, DrawStage stage) const override {
    if (stage != DrawStage::cells || !layers.on(0) || !(tracker_cell_ > 0)) return;
    // The DDA cells up to the nearest non-zero one, at the grid's cell size when they were walked.
    const double g = tracker_cell_;
    for (CellIndex c : wall_.tracker) {
      const Vec2 lo{c.i * g, c.j * g}, hi{(c.i + 1) * g, (c.j + 1) * g};
      const std::array<Vec2, 4> outline = {lo, Vec2{hi.x, lo.y}, hi, Vec2{lo.x, hi.y}};
      draw.polyline(outline, kTrackerColour, 2.0f, true);
    }
  }

  std::string status() const override {
    char s[128];
    if (wall_.distance) {
      std::snprintf(s, sizeof s, "wall at %.2f: %s", *wall_.distance, reason_);
    } else {
      std::snprintf(s, sizeof s, "no wall on the tracker: %s", reason_);
    }
    return s;
  }

 private:
  double near_, far_;  ///< robot widths
  double look_ahead_;  ///< units
  double search_;      ///< radians
  SpinDetector spin_;
  double free_run_ = 0.0;  ///< units left to drive ignoring the band and the query
  Command spin_turn_;      ///< the turn still to make to the clearest heading after a spin
  std::vector<CellVisit> visits_;
  WallSensor wall_;
  double tracker_cell_ = 0.0;
  bool following_ = false;  ///< a wall has been in or inside the band since it was last lost
  double searched_ = 0.0;   ///< radians turned towards a lost wall
  CommandKind moved_ = CommandKind::none;  ///< the last move that was made (not undone)
  Command last_;
  Escape escape_;
  const char* reason_ = "";
};

}  // namespace

StrategyInfo wall_following_info() {
  StrategyInfo info;
  info.name = "wall-following";
  info.number = 1;
  info.summary =
      "keeps a wall on its right between one and two robot widths, seen through a DDA ray from "
      "the front-right corner (thesis 4.1)";
  info.params = {
      {"near", 1.0, 0.0, 1e6, "turn away below this distance to the wall, robot widths"},
      {"far", 2.0, 0.0, 1e6, "turn towards above this distance to the wall, robot widths"},
      {"lookAhead", 0.5, 0.0, 1e6,
       "forward travel the collision query checks before each forward move, units"},
      {"searchTurn", 270.0, 0.0, 1e6,
       "after losing the wall, turn towards it at most this much before driving straight to "
       "find another, degrees"},
      {"spinLimit", 360.0, 0.0, 1e6,
       "turning without getting a robot width away after which the band and the query are "
       "ignored for a robot width of travel, degrees"},
  };
  info.layers = {{"tracker",
                  "Wall tracker cells",
                  'T',
                  {{DrawLayer::Mark::outline, kTrackerColour, "wall tracker cells"}}}};
  info.check = [](const StrategyParams& p) -> std::optional<std::string> {
    if (p.at("near") > p.at("far")) return "near must not exceed far";
    return std::nullopt;
  };
  info.make = [](const StrategyParams& p) -> std::unique_ptr<Strategy> {
    return std::make_unique<WallFollowing>(p);
  };
  return info;
}

}  // namespace scout
