#pragma once

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

namespace scout::io {

/// Appends `v` as a JSON number in the shortest form that reads back to the same double
/// (std::to_chars), or `null` when it is not finite.
void append_number(std::string& out, double v);
void append_number(std::string& out, std::uint64_t v);
/// Appends `v` or `null`.
void append_number(std::string& out, std::optional<double> v);
void append_bool(std::string& out, bool v);
/// Appends a JSON array of numbers, `[a,b,…]`.
void append_numbers(std::string& out, std::initializer_list<double> values);
/// Appends a JSON string literal with the required escapes.
void append_string(std::string& out, std::string_view s);

}  // namespace scout::io
