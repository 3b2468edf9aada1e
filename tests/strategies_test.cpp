// The four thesis strategies in every bundled environment: no overlap with obstacles,
// the decision rules visible in the executed commands, and completeness against random-walk's.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <set>
#include <string>

#include "core/random/rng.h"
#include "core/sim/simulation.h"
#include "io/config.h"
#include "oracle.h"
#include "support.h"

namespace scout {
namespace {

const char* const kConfigs[] = {"configs/example.xml", "configs/referenced.xml",
                                "configs/cluttered.xml"};
const char* const kStrategies[] = {"wall-following", "random-avoidance", "direct-quadrants",
                                   "implied-quadrants"};

/// (environment, strategy) pairs whose mean completeness over 10 seeds is not above
/// random-walk's; docs/strategies.md says why. The test checks this list both ways.
const std::set<std::pair<std::string, std::string>> kWorseThanRandomWalk = {
    {"example", "wall-following"},      {"example", "random-avoidance"},
    {"example", "direct-quadrants"},    {"open", "wall-following"},
    {"open", "random-avoidance"},       {"cluttered", "wall-following"},
    {"cluttered", "random-avoidance"},  {"cluttered", "direct-quadrants"},
    {"cluttered", "implied-quadrants"},
};

std::shared_ptr<ScenarioSpec> spec_for(const char* config, const std::string& strategy) {
  const io::Config c = io::load_config(testing::source_path(config));
  auto spec = std::make_shared<ScenarioSpec>(c.scenario);
  spec->strategy = strategy;
  spec->strategy_params = default_params(*find_strategy(strategy));
  spec->runtime = 120;
  return spec;
}

TEST(Strategies, NoOverlapAndTheirRulesHoldInEveryBundledEnvironment) {
  const double shrink = 2e-9;
  for (const char* config : kConfigs) {
    for (const char* strategy : kStrategies) {
      SCOPED_TRACE(std::string(config) + " " + strategy);
      const auto spec = spec_for(config, strategy);
      const auto env = build_environment(spec->environment);
      std::vector<oracle::Ring> rings;
      for (const ObstacleSpec& o : spec->environment.obstacles) rings.push_back(o.vertices);
      Simulation sim(spec, env, test_seed(2011, spec->environment.name, strategy, 0));
      CommandKind moved = CommandKind::none;  // the last move made (not undone)
      bool after_backward = false;
      std::map<CommandKind, int> kinds;
      while (!sim.finished()) {
        const StepRecord& r = sim.step();
        ++kinds[r.command.kind];
        const oracle::Ring body =
            oracle::rectangle(r.pose.position, r.pose.heading, spec->robot.width - shrink,
                              spec->robot.height - shrink);
        for (const oracle::Ring& o : rings) {
          ASSERT_FALSE(oracle::closed_regions_meet(body, o)) << "step " << r.step;
        }
        if (std::string(strategy) == "wall-following") {
          // Eq. 4.4: never the inverse of the previous move made.
          ASSERT_NE(r.command.kind, inverse(moved)) << "step " << r.step;
        } else if (after_backward) {
          // The backwards flag: no forward move right after a backward one.
          ASSERT_NE(r.command.kind, CommandKind::forward) << "step " << r.step;
        }
        after_backward = r.command.kind == CommandKind::backward && !r.motion.collided;
        if (!r.motion.collided) moved = r.command.kind;
      }
      EXPECT_GT(kinds[CommandKind::forward], 0);
      EXPECT_GT(kinds[CommandKind::left] + kinds[CommandKind::right], 0);
    }
  }
}

TEST(Strategies, CompletenessAgainstRandomWalkOverTenSeeds) {
  for (const char* config : kConfigs) {
    const auto mean_completeness = [&](const std::string& strategy) {
      const auto spec = spec_for(config, strategy);
      const auto env = build_environment(spec->environment);
      double sum = 0;
      for (std::uint64_t t = 0; t < 10; ++t) {
        Simulation sim(spec, env, test_seed(1, spec->environment.name, strategy, t));
        while (!sim.finished()) sim.step();
        sum += sim.metrics().completeness;
      }
      return sum / 10;
    };
    const double floor = mean_completeness("random-walk");
    const std::string env = spec_for(config, "random-walk")->environment.name;
    for (const char* strategy : kStrategies) {
      const double c = mean_completeness(strategy);
      const bool worse = kWorseThanRandomWalk.count({env, strategy}) > 0;
      std::printf("%-10s %-18s completeness %.4f vs random-walk %.4f\n", env.c_str(), strategy, c,
                  floor);
      if (worse) {
        EXPECT_LE(c, floor) << env << " " << strategy << ": listed as worse, but is not";
      } else {
        EXPECT_GT(c, floor) << env << " " << strategy;
      }
    }
  }
}

}  // namespace
}  // namespace scout
