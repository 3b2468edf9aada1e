#include <algorithm>
#include <charconv>
#include <cmath>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

#include "core/strategy/frontier.h"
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
      implied_quadrants_info(), random_walk_info(),      frontier_info(),
  };
  return all;
}

/// Strategies added at run time, newest last; a deque so that entries never move.
struct RuntimeStrategies {
  std::mutex mutex;
  std::deque<StrategyInfo> entries;
};

RuntimeStrategies& runtime_strategies() {
  static RuntimeStrategies all;
  return all;
}

const StrategyInfo* find_builtin(std::string_view key) {
  int number = 0;
  const auto [end, ec] = std::from_chars(key.data(), key.data() + key.size(), number);
  const bool numeric = ec == std::errc() && end == key.data() + key.size() && number > 0;
  for (const StrategyInfo& s : registry()) {
    if (numeric ? s.number == number : s.name == key) return &s;
  }
  return nullptr;
}
}  // namespace

std::span<const StrategyInfo> strategies() {
  return registry();
}

std::optional<std::string> register_strategy(StrategyInfo info) {
  if (info.name.empty()) return "a strategy needs a name";
  if (find_builtin(info.name) != nullptr) {
    return "strategy " + info.name + " is built in and cannot be replaced";
  }
  if (info.number != 0) return "only built-in strategies have numeric aliases";
  if (!info.make) return "strategy " + info.name + " has no factory";
  for (const StrategyParam& p : info.params) {
    const bool finite = std::isfinite(p.min) && std::isfinite(p.max);
    if (!finite || !(p.min <= p.default_value && p.default_value <= p.max)) {
      return "strategy " + info.name + ": parameter " + p.name +
             " needs min ≤ default ≤ max, all finite";
    }
  }
  RuntimeStrategies& runtime = runtime_strategies();
  const std::lock_guard lock(runtime.mutex);
  runtime.entries.push_back(std::move(info));
  return std::nullopt;
}

const StrategyInfo* find_strategy(std::string_view key) {
  if (const StrategyInfo* builtin = find_builtin(key)) return builtin;
  RuntimeStrategies& runtime = runtime_strategies();
  const std::lock_guard lock(runtime.mutex);
  for (auto it = runtime.entries.rbegin(); it != runtime.entries.rend(); ++it) {
    if (it->name == key) return &*it;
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
  RuntimeStrategies& runtime = runtime_strategies();
  const std::lock_guard lock(runtime.mutex);
  std::vector<std::string_view> names;
  for (const StrategyInfo& s : runtime.entries) {
    if (std::find(names.begin(), names.end(), s.name) == names.end()) names.push_back(s.name);
  }
  for (std::string_view name : names) out.append(", ").append(name);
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
