#include "io/strategy_reader.h"

#include <algorithm>
#include <optional>

#include "core/sim/parameters.h"
#include "io/values.h"
#include "io/xml.h"

namespace scout::io {

StrategyReader::StrategyReader(const XmlElement& strategy, std::string file)
    : file_(std::move(file)), last_line_(strategy.line()) {
  const std::string text = strategy.text();
  const std::string_view key = trim_xml_space(text);
  info_ = find_strategy(key);
  if (info_ == nullptr) {
    throw InputError(file_, strategy.line(),
                     "unknown strategy " + quote(key) + "; known strategies: " + strategy_names());
  }
  params_ = default_params(*info_);
}

void StrategyReader::add(const XmlElement& param) {
  const std::string name(trim_xml_space(param.attribute("name").value_or("")));
  const long name_line = param.attribute_line("name");
  const auto declared = std::find_if(info_->params.begin(), info_->params.end(),
                                     [&](const StrategyParam& d) { return d.name == name; });
  if (declared == info_->params.end()) {
    const std::string names = parameter_names(*info_);
    throw InputError(file_, name_line,
                     "strategy " + info_->name + " has no parameter " + quote(name) +
                         (names.empty() ? "; it has no parameters" : "; its parameters: " + names));
  }
  if (!given_.insert(name).second) {
    throw InputError(file_, name_line, "parameter " + name + " is given twice");
  }
  const std::string text = param.attribute("value").value_or("");
  const std::optional<double> v = parse_finite(text);
  if (!v || !(*v >= declared->min) || *v > declared->max) {
    throw InputError(file_, param.attribute_line("value"),
                     "parameter " + name + " must be " +
                         range_expectation(declared->min, false, declared->max) + ", got " +
                         quote(trim_xml_space(text)));
  }
  params_[name] = *v;
  last_line_ = param.line();
}

StrategyChoice StrategyReader::finish() const {
  if (info_->check) {
    if (const std::optional<std::string> why = info_->check(params_)) {
      throw InputError(file_, last_line_, "strategy " + info_->name + ": " + *why);
    }
  }
  return {info_->name, params_};
}

}  // namespace scout::io
