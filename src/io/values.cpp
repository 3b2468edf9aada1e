#include "io/values.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "io/error.h"

namespace scout::io {

namespace {
bool is_xml_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

template <typename T>
std::optional<T> parse_whole(std::string_view text) {
  const std::string_view t = trim_xml_space(text);
  if (t.empty()) return std::nullopt;
  T value{};
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (ec != std::errc() || end != t.data() + t.size()) return std::nullopt;
  return value;
}
}  // namespace

std::string_view trim_xml_space(std::string_view text) {
  while (!text.empty() && is_xml_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_xml_space(text.back())) text.remove_suffix(1);
  return text;
}

std::optional<double> parse_finite(std::string_view text) {
  const std::optional<double> v = parse_whole<double>(text);
  if (!v || !std::isfinite(*v)) return std::nullopt;
  return v;
}

std::optional<std::int64_t> parse_int64(std::string_view text) {
  return parse_whole<std::int64_t>(text);
}

std::optional<std::uint64_t> parse_uint64(std::string_view text) {
  return parse_whole<std::uint64_t>(text);
}

std::optional<char32_t> control_character(std::string_view text) {
  for (std::size_t k = 0; k < text.size(); ++k) {
    const auto u = static_cast<unsigned char>(text[k]);
    if (u < 0x20 || u == 0x7F) return char32_t{u};
    // C1 controls are U+0080–U+009F: 0xC2 followed by 0x80–0x9F.
    if (u == 0xC2 && k + 1 < text.size()) {
      const auto next = static_cast<unsigned char>(text[k + 1]);
      if (next >= 0x80 && next <= 0x9F) return char32_t{next};
    }
  }
  return std::nullopt;
}

void check_name(std::string_view name, const std::string& file, long line, std::string_view label) {
  const std::optional<char32_t> c = control_character(name);
  if (!c) return;
  char code[16];
  std::snprintf(code, sizeof code, "U+%04X", static_cast<unsigned>(*c));
  throw InputError(file, line,
                   std::string(label) + " must not contain control characters, got " + quote(name) +
                       " (" + code + ")");
}

std::string quote(std::string_view text) {
  constexpr std::size_t kMaxBytes = 40;
  std::string_view shown = text.substr(0, kMaxBytes);
  // Do not cut a UTF-8 sequence in half: drop trailing continuation bytes and their lead byte.
  if (shown.size() < text.size()) {
    while (!shown.empty() && (static_cast<unsigned char>(shown.back()) & 0xC0) == 0x80) {
      shown.remove_suffix(1);
    }
    if (!shown.empty() && (static_cast<unsigned char>(shown.back()) & 0x80) != 0) {
      shown.remove_suffix(1);
    }
  }
  std::string out = "\"";
  for (char c : shown) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7F) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", static_cast<unsigned>(u));
      out += buf;
    } else {
      out += c;
    }
  }
  if (shown.size() < text.size()) out += "…";
  out += '"';
  return out;
}

double parameter_value(const Parameter& p, std::string_view text, const std::string& file,
                       long line, std::string_view label) {
  const std::optional<double> v = parse_finite(text);
  if (!v || !within_bounds(p, *v)) {
    std::string message(label);
    message += ' ';
    message += bounds_message(p, trim_xml_space(text));
    throw InputError(file, line, message);
  }
  return *v;
}

std::string resolve_beside(const std::string& referring_file, std::string_view target) {
  namespace fs = std::filesystem;
  return (fs::path(referring_file).parent_path() / fs::path(target)).lexically_normal().string();
}

std::string element_tag(std::string_view name) {
  // Appended rather than `"<" + std::string(name) + ">"`, on which GCC 12 at -O3 warns falsely
  // (-Wrestrict).
  std::string out;
  out.reserve(name.size() + 2);
  out += '<';
  out += name;
  out += '>';
  return out;
}

}  // namespace scout::io
