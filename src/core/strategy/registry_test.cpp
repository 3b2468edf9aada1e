#include <gtest/gtest.h>

#include <memory>

#include "core/strategy/random_walk.h"
#include "core/strategy/strategy.h"

namespace scout {
namespace {

StrategyInfo runtime_info(const std::string& name, double default_value = 1.0) {
  StrategyInfo info;
  info.name = name;
  info.params = {{"speed", default_value, 0.0, 2.0, "a tunable"}};
  info.make = random_walk_info().make;
  return info;
}

TEST(RuntimeStrategy, IsFoundByNameAndListedLast) {
  EXPECT_EQ(find_strategy("test-runtime"), nullptr);
  ASSERT_EQ(register_strategy(runtime_info("test-runtime")), std::nullopt);
  const StrategyInfo* found = find_strategy("test-runtime");
  ASSERT_NE(found, nullptr);
  EXPECT_EQ(found->name, "test-runtime");
  EXPECT_EQ(default_params(*found).at("speed"), 1.0);
  const std::string names = strategy_names();
  EXPECT_EQ(names.substr(names.size() - std::string(", test-runtime").size()), ", test-runtime");
  // Built-ins alone are strategies(); the run-time one is not among them.
  for (const StrategyInfo& s : strategies()) EXPECT_NE(s.name, "test-runtime");
}

TEST(RuntimeStrategy, ALaterRegistrationReplacesAndEarlierPointersStayValid) {
  ASSERT_EQ(register_strategy(runtime_info("test-replaced", 0.5)), std::nullopt);
  const StrategyInfo* first = find_strategy("test-replaced");
  ASSERT_NE(first, nullptr);
  for (int k = 0; k < 100; ++k) {  // enough entries to make a vector reallocate
    ASSERT_EQ(register_strategy(runtime_info("test-filler-" + std::to_string(k))), std::nullopt);
  }
  ASSERT_EQ(register_strategy(runtime_info("test-replaced", 1.5)), std::nullopt);
  EXPECT_EQ(first->params.front().default_value, 0.5);
  EXPECT_EQ(find_strategy("test-replaced")->params.front().default_value, 1.5);
  const std::string names = strategy_names();
  EXPECT_EQ(names.find("test-replaced"), names.rfind("test-replaced"));  // listed once
}

TEST(RuntimeStrategy, BadDeclarationsAreRefused) {
  EXPECT_EQ(register_strategy(runtime_info("random-walk")),
            "strategy random-walk is built in and cannot be replaced");
  EXPECT_EQ(register_strategy(runtime_info("1")),
            "strategy 1 is built in and cannot be replaced");  // wall-following's number
  EXPECT_EQ(register_strategy(runtime_info("")), "a strategy needs a name");
  StrategyInfo numbered = runtime_info("test-numbered");
  numbered.number = 9;
  EXPECT_EQ(register_strategy(numbered), "only built-in strategies have numeric aliases");
  StrategyInfo no_factory = runtime_info("test-no-factory");
  no_factory.make = nullptr;
  EXPECT_EQ(register_strategy(no_factory), "strategy test-no-factory has no factory");
  EXPECT_EQ(register_strategy(runtime_info("test-out-of-bounds", 3.0)),
            "strategy test-out-of-bounds: parameter speed needs min ≤ default ≤ max, all finite");
  EXPECT_EQ(find_strategy("test-out-of-bounds"), nullptr);
}

}  // namespace
}  // namespace scout
