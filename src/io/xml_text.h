#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

// Byte-level checks and rewrites of an XML file's text, done before libxml2 sees it.

namespace scout::io {

/// The 1-based line of byte `offset` in `text` (lines end at '\n', as libxml2 counts them).
long line_at(std::string_view text, std::size_t offset);

/// Throws InputError unless `text` can be a Scout XML file: well-formed UTF-8 (not UTF-16 or
/// UTF-32, named as such by byte-order mark or NUL pattern; no NUL byte) and, after an optional
/// UTF-8 byte-order mark and white space, starting with '<'. This also keeps libxml2 from switching
/// to an encoding the other text checks cannot read.
void check_xml_text(std::string_view text, const std::string& file);

/// Replaces the document type declaration (`<!DOCTYPE …>`, with its optional external id and
/// internal subset) in the prolog of `text` by spaces, keeping every line break, so the file is
/// parsed without any DTD of its own and line numbers stay true. Throws InputError at the line
/// of an `<!ENTITY` declaration in the internal subset, of a second `<!DOCTYPE`, or of a
/// declaration that never ends.
void blank_doctype(std::string& text, const std::string& file);

/// Where a start tag (or empty-element tag) and its attributes begin.
struct StartTag {
  long line = 0;                                         ///< Line of the '<'.
  std::vector<std::pair<std::string, long>> attributes;  ///< Name and line of each attribute.
};

/// The start tags of a well-formed document, in document order (that is, in pre-order of its
/// element tree). Markup inside comments, CDATA sections and processing instructions is skipped.
std::vector<StartTag> scan_start_tags(std::string_view text);

}  // namespace scout::io
