#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/sim/parameters.h"

namespace scout::io {

/// `text` without leading and trailing XML white space (space, tab, CR, LF).
std::string_view trim_xml_space(std::string_view text);

/// The finite number that `text` spells, trimmed, in the C locale's syntax (std::from_chars), or
/// nullopt when the whole trimmed text is not one finite number ("nan", "inf", "1e999", "2 m").
std::optional<double> parse_finite(std::string_view text);

/// The integer that the whole trimmed `text` spells (decimal, optional leading '-'), or nullopt
/// when it is not one or does not fit in 64 bits.
std::optional<std::int64_t> parse_int64(std::string_view text);

/// The non-negative integer that the whole trimmed `text` spells (decimal), or nullopt when it is
/// not one or exceeds 2^64 − 1.
std::optional<std::uint64_t> parse_uint64(std::string_view text);

/// `text` in double quotes for an error message: at most 40 bytes (then "…"), control characters
/// escaped, so the message stays one short line.
std::string quote(std::string_view text);

/// The first control character in `text` (U+0000–U+001F, U+007F, or U+0080–U+009F written in
/// UTF-8) as its code point, or nullopt when there is none.
std::optional<char32_t> control_character(std::string_view text);

/// Refuses a name (an environment's, a suite's) holding a control character: names go into
/// CSV files, reports and one-line messages. Throws InputError at `file`:`line` saying that
/// `label` ("<environment> name") must not contain control characters, with the character.
void check_name(std::string_view name, const std::string& file, long line, std::string_view label);

/// The value (user units) of scenario parameter `p` as written in `text`; throws InputError at
/// `file`:`line` ("" and 0 for the command line) with `label` and bounds_message() when it is not
/// a finite number within `p`'s bounds. Every way a parameter enters goes through here.
double parameter_value(const Parameter& p, std::string_view text, const std::string& file,
                       long line, std::string_view label);

/// A path named in `referring_file` (a config, suite or environment file), resolved against
/// that file's folder.
std::string resolve_beside(const std::string& referring_file, std::string_view target);

/// "<name>", the way messages name an element.
std::string element_tag(std::string_view name);

}  // namespace scout::io
