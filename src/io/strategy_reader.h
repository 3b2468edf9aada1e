#pragma once

#include <set>
#include <string>
#include <string_view>

#include "core/strategy/strategy.h"
#include "io/error.h"

namespace scout::io {

class XmlElement;

/// A strategy and its resolved tunables, as a config's <behaviour> or a suite's <strategies>
/// names them.
struct StrategyChoice {
  std::string name;       ///< Canonical registered name.
  StrategyParams params;  ///< Every declared parameter, defaults filled in.
};

/// Reads one `<strategy>` and the `<param name=… value=…/>` elements that go with it, the same way
/// for configs and suites: an unknown strategy, an undeclared or repeated parameter and a value
/// outside the parameter's bounds are refused naming the file and line, then the strategy's own
/// check of its parameters runs. Throws InputError.
class StrategyReader {
 public:
  /// Looks the strategy up by the name or number written in `strategy`.
  StrategyReader(const XmlElement& strategy, std::string file);

  /// The registry's entry of the strategy.
  const StrategyInfo& info() const { return *info_; }
  /// Adds one `<param>`.
  void add(const XmlElement& param);
  /// The strategy with its parameters, after its own check.
  StrategyChoice finish() const;

 private:
  const StrategyInfo* info_ = nullptr;
  std::string file_;
  StrategyParams params_;
  std::set<std::string, std::less<>> given_;
  long last_line_ = 0;
};

}  // namespace scout::io
