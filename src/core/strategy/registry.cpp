#include <charconv>
#include <vector>

#include "core/strategy/random_walk.h"
#include "core/strategy/strategy.h"

namespace scout {

namespace {
/// The registry: adding a strategy is its own file plus one line here.
const std::vector<StrategyInfo>& registry() {
  static const std::vector<StrategyInfo> all = {
      random_walk_info(),
  };
  return all;
}
}  // namespace

std::span<const StrategyInfo> strategies() {
  return registry();
}

const StrategyInfo* find_strategy(std::string_view key) {
  int number = 0;
  const auto [end, ec] = std::from_chars(key.data(), key.data() + key.size(), number);
  const bool numeric = ec == std::errc() && end == key.data() + key.size() && number > 0;
  for (const StrategyInfo& s : registry()) {
    if (numeric ? s.number == number : s.name == key) return &s;
  }
  return nullptr;
}

StrategyParams default_params(const StrategyInfo& info) {
  StrategyParams p;
  for (const StrategyParam& d : info.params) p.emplace(d.name, d.default_value);
  return p;
}

}  // namespace scout
