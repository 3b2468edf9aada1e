#include "report/stats_csv.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "io/error.h"

namespace scout::report {
namespace {

std::string number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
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

}  // namespace

std::string format_stats_csv(const std::vector<stats::PairStats>& stats) {
  std::string out = std::string(kStatsHeader) + "\n";
  for (const stats::PairStats& s : stats) {
    out += field(s.environment) + "," + field(s.strategy) + "," + std::to_string(s.n) + "," +
           number(s.c_mean) + "," + number(s.c_var) + "," + number(s.a_mean) + "," +
           number(s.a_var) + "," + (s.e_mean ? number(*s.e_mean) : "") + "," + number(s.e_frac) +
           "\n";
  }
  return out;
}

std::vector<stats::PairStats> parse_stats_csv(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  std::string line;
  long n = 0;
  bool header = false;
  std::vector<stats::PairStats> out;
  std::set<std::pair<std::string, std::string>> seen;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (!header) {
      if (line != kStatsHeader) {
        throw io::InputError(path, n, std::string("expected the header \"") + kStatsHeader + "\"");
      }
      header = true;
      continue;
    }
    const std::vector<std::string> f = split(line, path, n);
    if (f.size() != 9) {
      throw io::InputError(path, n, "expected 9 fields, found " + std::to_string(f.size()));
    }
    stats::PairStats s;
    s.environment = f[0];
    s.strategy = f[1];
    if (s.environment.empty() || s.strategy.empty()) {
      throw io::InputError(path, n, "empty environment or strategy");
    }
    if (!seen.insert({s.environment, s.strategy}).second) {
      throw io::InputError(path, n, "a second row for (" + s.environment + ", " + s.strategy + ")");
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
    s.c_mean = parse_number(f[3], "c_mean", path, n);
    s.c_var = parse_number(f[4], "c_var", path, n);
    s.a_mean = parse_number(f[5], "a_mean", path, n);
    s.a_var = parse_number(f[6], "a_var", path, n);
    if (!f[7].empty()) s.e_mean = parse_number(f[7], "e_mean", path, n);
    s.e_frac = parse_number(f[8], "e_frac", path, n);
    if (s.c_var < 0 || s.a_var < 0) throw io::InputError(path, n, "a variance is negative");
    if (s.e_frac < 0 || s.e_frac > 1) {
      throw io::InputError(path, n, "e_frac must be a fraction in [0, 1], not " + f[8]);
    }
    if (s.e_mean && *s.e_mean < 0) throw io::InputError(path, n, "e_mean is negative");
    if (s.e_mean.has_value() != (s.e_frac > 0)) {
      throw io::InputError(
          path, n,
          s.e_mean ? "e_mean is set but e_frac is 0" : "e_mean is empty but e_frac is not 0");
    }
    s.early_exits = static_cast<int>(std::lround(s.e_frac * s.n));
    out.push_back(std::move(s));
  }
  if (!header) throw io::InputError(path, 1, "empty file: expected the statistics header");
  if (out.empty()) throw io::InputError(path, n, "no statistics rows after the header");
  // Complete: every environment has a row for every strategy.
  std::vector<std::string> environments;
  std::vector<std::string> strategies;
  for (const stats::PairStats& s : out) {
    if (std::find(environments.begin(), environments.end(), s.environment) == environments.end()) {
      environments.push_back(s.environment);
    }
    if (std::find(strategies.begin(), strategies.end(), s.strategy) == strategies.end()) {
      strategies.push_back(s.strategy);
    }
  }
  for (const std::string& e : environments) {
    for (const std::string& st : strategies) {
      if (!seen.count({e, st})) {
        throw io::InputError(
            path, 0, "incomplete table: environment " + e + " has no row for strategy " + st);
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
