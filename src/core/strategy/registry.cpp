#include <algorithm>
#include <charconv>
#include <string>
#include <vector>

#include "core/strategy/quadrants.h"
#include "core/strategy/random_avoidance.h"
#include "core/strategy/random_walk.h"
#include "core/strategy/strategy.h"
#include "core/strategy/wall_following.h"

namespace scout {

namespace {
/// The registry: adding a strategy (with its overlays) is its own file plus one line here.
const std::vector<StrategyInfo>& registry() {
  static const std::vector<StrategyInfo> all = {
      wall_following_info(),    random_avoidance_info(), direct_quadrants_info(),
      implied_quadrants_info(), random_walk_info(),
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

StrategyParams resolve_params(const StrategyInfo& info, const StrategyParams& given) {
  StrategyParams p = default_params(info);
  for (const auto& [name, value] : given) p[name] = value;
  return p;
}

std::string strategy_names() {
  std::string out;
  for (const StrategyInfo& s : registry()) {
    if (!out.empty()) out += ", ";
    out += s.name;
    if (s.number > 0) out += " (" + std::to_string(s.number) + ")";
  }
  return out;
}

std::vector<DrawLayer> strategy_layers() {
  std::vector<DrawLayer> out;
  for (const StrategyInfo& s : registry()) {
    for (const DrawLayer& l : s.layers) {
      const auto same = [&](const DrawLayer& o) { return o.name == l.name; };
      if (std::find_if(out.begin(), out.end(), same) == out.end()) out.push_back(l);
    }
  }
  return out;
}

std::string parameter_names(const StrategyInfo& info) {
  std::string out;
  for (const StrategyParam& d : info.params) out += (out.empty() ? "" : ", ") + d.name;
  return out;
}

}  // namespace scout
