#include "report/stats_csv.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include "io/error.h"

namespace scout::report {
namespace {

std::string number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

/// Splits one CSV line into fields (RFC 4180 quoting, no line breaks inside quotes).
std::vector<std::string> split(const std::string& line, const std::string& path, long n) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  bool was_quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < line.size() && line[i + 1] == '"') {
          cur += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        cur += c;
      }
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
      was_quoted = false;
    } else if (c == '"' && cur.empty() && !was_quoted) {
      quoted = true;
      was_quoted = true;
    } else if (was_quoted) {
      throw io::InputError(path, n, "text after a closing quote");
    } else {
      cur += c;
    }
  }
  if (quoted) throw io::InputError(path, n, "unterminated quoted field");
  out.push_back(cur);
  return out;
}

double parse_number(const std::string& text, const char* name, const std::string& path, long n) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, v);
  if (text.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(v)) {
    throw io::InputError(path, n,
                         std::string(name) + " must be a finite number, not \"" + text + "\"");
  }
  return v;
}

std::vector<const RunField*> summarised(const RunSchema& schema) {
  std::vector<const RunField*> out;
  for (const RunField& f : schema) {
    if (f.summary != Summary::none) out.push_back(&f);
  }
  return out;
}

/// The CSV columns of one summarised field.
std::vector<std::string> columns_of(const RunField& f) {
  switch (f.summary) {
    case Summary::mean_ci:
      return {f.key + "_mean", f.key + "_var"};
    case Summary::fraction:
      return {f.key + "_frac"};
    case Summary::censored_time:
      return {f.key + "_mean", f.key + "_frac"};
    case Summary::survival:
      return {f.key + "_median", f.key + "_low", f.key + "_high", f.key + "_frac"};
    case Summary::outcome: {
      std::vector<std::string> out;
      for (const std::string& c : outcome_categories(f)) {
        out.push_back(f.key + "_" + c + "_n");
        out.push_back(f.key + "_" + c + "_frac");
      }
      return out;
    }
    case Summary::none:
      break;
  }
  return {};
}

std::string optional_number(const std::optional<double>& v) {
  return v ? number(*v) : std::string();
}

}  // namespace

std::string stats_header(const RunSchema& schema) {
  std::string out = "environment,variant,strategy,n";
  for (const RunField* f : summarised(schema)) {
    for (const std::string& c : columns_of(*f)) out += "," + c;
  }
  return out;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string format_stats_csv(const std::vector<stats::PairStats>& stats, const RunSchema& schema) {
  const std::vector<const RunField*> fields = summarised(schema);
  std::string out = stats_header(schema) + "\n";
  for (const stats::PairStats& s : stats) {
    out += csv_field(s.environment) + "," + csv_field(s.variant) + "," + csv_field(s.strategy) +
           "," + std::to_string(s.n);
    for (const RunField* f : fields) {
      const stats::FieldStats* fs = s.field(f->key);
      const stats::FieldStats none;
      const stats::FieldStats& v = fs != nullptr ? *fs : none;
      const auto append = [&out](const std::string& text) {
        out += ',';
        out += text;
      };
      switch (f->summary) {
        case Summary::mean_ci:
          append(optional_number(v.mean));
          append(number(v.var));
          break;
        case Summary::fraction:
          append(number(v.frac));
          break;
        case Summary::censored_time:
          append(optional_number(v.mean));
          append(number(v.frac));
          break;
        case Summary::survival:
          append(optional_number(v.median));
          append(optional_number(v.median_low));
          append(optional_number(v.median_high));
          append(number(v.frac));
          break;
        case Summary::outcome:
          for (std::size_t c = 0; c < outcome_categories(*f).size(); ++c) {
            append(std::to_string(c < v.counts.size() ? v.counts[c] : 0));
            append(number(c < v.fracs.size() ? v.fracs[c] : 0.0));
          }
          break;
        case Summary::none:
          break;
      }
    }
    out += "\n";
  }
  return out;
}

std::vector<stats::PairStats> parse_stats_csv(const std::string& text, const std::string& path,
                                              const RunSchema& schema) {
  // A table written by an older Scout, or holding only the thesis's columns (version 1, as its
  // published tables), has the columns of the fields up to its version.
  std::vector<const RunField*> fields = summarised(schema);
  const std::string header = stats_header(schema);
  std::size_t width = 0;
  std::istringstream in(text);
  std::string line;
  long n = 0;
  bool seen_header = false;
  std::vector<stats::PairStats> out;
  std::set<std::tuple<std::string, std::string, std::string>> seen;
  bool has_variant = true;  // a table before sweeps has no variant column
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (!seen_header) {
      const std::string old_prefix = "environment,strategy,n";
      // A table of version 3 may also predate the outcome columns (they came later in it).
      for (int version = schema_version(schema); version >= 1 && !seen_header; --version) {
        for (const bool outcomes : {true, false}) {
          RunSchema upto;
          for (const RunField& f : schema) {
            if (f.since <= version && (outcomes || f.summary != Summary::outcome)) {
              upto.push_back(f);
            }
          }
          const std::string want = stats_header(upto);
          const std::string old = old_prefix + want.substr(want.find(",n") + 2);
          if (line != want && line != old) continue;
          has_variant = line == want;
          std::erase_if(fields, [&](const RunField* f) {
            return f->since > version || (!outcomes && f->summary == Summary::outcome);
          });
          seen_header = true;
          break;
        }
      }
      if (!seen_header) {
        throw io::InputError(path, n, "expected the header \"" + header + "\"");
      }
      width = has_variant ? 4 : 3;
      for (const RunField* f : fields) width += columns_of(*f).size();
      continue;
    }
    std::vector<std::string> f = split(line, path, n);
    if (f.size() != width) {
      throw io::InputError(
          path, n,
          "expected " + std::to_string(width) + " fields, found " + std::to_string(f.size()));
    }
    std::string variant;
    if (has_variant) {
      variant = f[1];
      f.erase(f.begin() + 1);
    }
    stats::PairStats s;
    s.environment = f[0];
    s.strategy = f[1];
    s.variant = variant;
    if (s.environment.empty() || s.strategy.empty()) {
      throw io::InputError(path, n, "empty environment or strategy");
    }
    if (!seen.insert({s.variant, s.environment, s.strategy}).second) {
      throw io::InputError(path, n,
                           "a second row for (" + (s.variant.empty() ? "" : s.variant + ", ") +
                               s.environment + ", " + s.strategy + ")");
    }
    {
      int count = 0;
      const char* end = f[2].data() + f[2].size();
      const auto r = std::from_chars(f[2].data(), end, count);
      if (f[2].empty() || r.ec != std::errc() || r.ptr != end || count < 1) {
        throw io::InputError(path, n, "n must be a positive integer, not \"" + f[2] + "\"");
      }
      s.n = count;
    }
    std::size_t i = 3;
    for (const RunField* field_of : fields) {
      const std::vector<std::string> names = columns_of(*field_of);
      stats::FieldStats v;
      v.key = field_of->key;
      const auto read = [&](std::size_t k) {
        return parse_number(f[i + k], names[k].c_str(), path, n);
      };
      const auto fraction = [&](std::size_t k) {
        const double x = read(k);
        if (x < 0 || x > 1) {
          throw io::InputError(path, n,
                               names[k] + " must be a fraction in [0, 1], not " + f[i + k]);
        }
        return x;
      };
      switch (field_of->summary) {
        case Summary::mean_ci:
          v.summary = stats::Summary::mean_ci;
          if (!f[i].empty() || !field_of->nullable) v.mean = read(0);
          v.var = read(1);
          if (v.var < 0) throw io::InputError(path, n, "a variance is negative");
          v.count = v.mean ? s.n : 0;
          break;
        case Summary::fraction:
          v.summary = stats::Summary::fraction;
          v.frac = fraction(0);
          v.count = s.n;
          break;
        case Summary::censored_time:
          v.summary = stats::Summary::censored_time;
          if (!f[i].empty()) v.mean = read(0);
          v.frac = fraction(1);
          if (v.mean && *v.mean < 0) throw io::InputError(path, n, names[0] + " is negative");
          if (v.mean.has_value() != (v.frac > 0)) {
            throw io::InputError(path, n,
                                 v.mean ? names[0] + " is set but " + names[1] + " is 0"
                                        : names[0] + " is empty but " + names[1] + " is not 0");
          }
          v.count = static_cast<int>(std::lround(v.frac * s.n));
          break;
        case Summary::survival: {
          v.summary = stats::Summary::survival;
          std::optional<double>* times[] = {&v.median, &v.median_low, &v.median_high};
          for (std::size_t k = 0; k < 3; ++k) {
            if (f[i + k].empty()) continue;
            *times[k] = read(k);
            if (**times[k] < 0) throw io::InputError(path, n, names[k] + " is negative");
          }
          if ((v.median_low && v.median && *v.median_low > *v.median) ||
              (v.median_high && v.median && *v.median_high < *v.median)) {
            throw io::InputError(path, n, names[0] + " lies outside its interval");
          }
          v.frac = fraction(3);
          v.count = static_cast<int>(std::lround(v.frac * s.n));
          break;
        }
        case Summary::outcome: {
          v.summary = stats::Summary::outcome;
          v.categories = outcome_categories(*field_of);
          for (std::size_t c = 0; c < v.categories.size(); ++c) {
            const std::string& count = f[i + 2 * c];
            int k = 0;
            const char* end = count.data() + count.size();
            const auto r = std::from_chars(count.data(), end, k);
            if (count.empty() || r.ec != std::errc() || r.ptr != end || k < 0) {
              throw io::InputError(path, n,
                                   names[2 * c] + " must be a count ≥ 0, not \"" + count + "\"");
            }
            v.counts.push_back(k);
            v.count += k;
            v.fracs.push_back(fraction(2 * c + 1));
          }
          if (v.count > s.n) {
            throw io::InputError(path, n, "the " + field_of->key + " counts add up to more than n");
          }
          break;
        }
        case Summary::none:
          break;
      }
      i += names.size();
      s.fields.push_back(std::move(v));
    }
    stats::set_criteria(s);
    out.push_back(std::move(s));
  }
  if (!seen_header) {
    throw io::InputError(path, 1, "empty file: expected the statistics header");
  }
  if (out.empty()) throw io::InputError(path, n, "no statistics rows after the header");
  // Complete: every variant and environment has a row for every strategy.
  std::vector<std::string> variants;
  std::vector<std::string> environments;
  std::vector<std::string> strategies;
  for (const stats::PairStats& s : out) {
    if (std::find(variants.begin(), variants.end(), s.variant) == variants.end()) {
      variants.push_back(s.variant);
    }
    if (std::find(environments.begin(), environments.end(), s.environment) == environments.end()) {
      environments.push_back(s.environment);
    }
    if (std::find(strategies.begin(), strategies.end(), s.strategy) == strategies.end()) {
      strategies.push_back(s.strategy);
    }
  }
  for (const std::string& v : variants) {
    for (const std::string& e : environments) {
      for (const std::string& st : strategies) {
        if (!seen.count({v, e, st})) {
          throw io::InputError(path, 0,
                               "incomplete table: " + (v.empty() ? "" : "variant " + v + ", ") +
                                   "environment " + e + " has no row for strategy " + st);
        }
      }
    }
  }
  return out;
}

std::vector<stats::PairStats> read_stats_csv(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw io::InputError(path, 0, "no such file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw io::InputError(path, 0, "cannot read file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw io::InputError(path, 0, "cannot read file");
  return parse_stats_csv(text.str(), path);
}

}  // namespace scout::report
