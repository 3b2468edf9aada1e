#include "results/json.h"

#include "io/json.h"

namespace scout::results {

std::string run_json(const RunRecord& record, const RunSchema& schema) {
  std::string s = "{";
  for (const RunField& f : schema) {
    if (!f.json) continue;
    if (s.size() > 1) s += ',';
    io::append_string(s, f.name);
    s += ':';
    const FieldValue v = f.get(record);
    if (std::holds_alternative<std::monostate>(v)) {
      s += "null";
    } else if (const auto* i = std::get_if<std::int64_t>(&v)) {
      s += std::to_string(*i);
    } else if (const auto* u = std::get_if<std::uint64_t>(&v)) {
      io::append_number(s, *u);
    } else if (const auto* d = std::get_if<double>(&v)) {
      io::append_number(s, *d);
    } else if (const auto* b = std::get_if<bool>(&v)) {
      io::append_bool(s, *b);
    } else {
      io::append_string(s, std::get<std::string>(v));
    }
  }
  return s + "}";
}

}  // namespace scout::results
