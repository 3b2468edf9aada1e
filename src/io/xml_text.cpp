#include "io/xml_text.h"

#include <algorithm>
#include <cstdio>

#include "io/error.h"

namespace scout::io {

namespace {

bool is_xml_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

bool at(std::string_view text, std::size_t pos, std::string_view token) {
  return text.substr(pos, token.size()) == token;
}

/// The position just after the first `terminator` at or after `pos`, or npos.
std::size_t after(std::string_view text, std::size_t pos, std::string_view terminator) {
  const std::size_t found = text.find(terminator, pos);
  return found == std::string_view::npos ? found : found + terminator.size();
}

/// The position just after the literal opened by the quote at `pos`, or npos.
std::size_t after_literal(std::string_view text, std::size_t pos) {
  return after(text, pos + 1, text.substr(pos, 1));
}

/// The wide encoding `text` starts in, by its byte-order mark or, without one, by the pattern of
/// NUL bytes around a leading '<' (as XML 1.0's appendix F detects it); empty when neither.
std::string_view wide_encoding(std::string_view text) {
  if (at(text, 0, std::string_view("\x00\x00\xFE\xFF", 4)) ||
      at(text, 0, std::string_view("\x00\x00\x00<", 4))) {
    return "UTF-32 (big-endian)";
  }
  if (at(text, 0, std::string_view("\xFF\xFE\x00\x00", 4)) ||
      at(text, 0, std::string_view("<\x00\x00\x00", 4))) {
    return "UTF-32 (little-endian)";
  }
  if (at(text, 0, "\xFE\xFF") || at(text, 0, std::string_view("\x00<", 2))) {
    return "UTF-16 (big-endian)";
  }
  if (at(text, 0, "\xFF\xFE") || at(text, 0, std::string_view("<\x00", 2))) {
    return "UTF-16 (little-endian)";
  }
  return {};
}

/// The offset of the first byte of `text` that does not start or continue a well-formed UTF-8
/// sequence (no overlong forms, surrogates or code points above U+10FFFF), or npos.
std::size_t invalid_utf8(std::string_view text) {
  std::size_t pos = 0;
  while (pos < text.size()) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = byte(pos);
    if (lead < 0x80) {
      ++pos;
      continue;
    }
    std::size_t length = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // the range of the second byte
    if (lead >= 0xC2 && lead <= 0xDF) {
      length = 2;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
      length = 3;
      if (lead == 0xE0) lo = 0xA0;
      if (lead == 0xED) hi = 0x9F;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
      length = 4;
      if (lead == 0xF0) lo = 0x90;
      if (lead == 0xF4) hi = 0x8F;
    } else {
      return pos;
    }
    if (pos + length > text.size()) return pos;
    if (byte(pos + 1) < lo || byte(pos + 1) > hi) return pos;
    for (std::size_t k = 2; k < length; ++k) {
      if (byte(pos + k) < 0x80 || byte(pos + k) > 0xBF) return pos;
    }
    pos += length;
  }
  return std::string_view::npos;
}

constexpr std::string_view kDoctype = "<!DOCTYPE";

/// The end (one past '>') of the document type declaration starting at `start`. Throws on an
/// entity declaration in its internal subset or when it never ends.
std::size_t doctype_end(std::string_view text, std::size_t start, const std::string& file) {
  const auto unterminated = [&] {
    return InputError(file, line_at(text, start), "the <!DOCTYPE declaration never ends");
  };
  std::size_t pos = start + kDoctype.size();
  bool in_subset = false;
  while (pos < text.size()) {
    const char c = text[pos];
    if (c == '"' || c == '\'') {
      pos = after_literal(text, pos);
    } else if (in_subset && at(text, pos, "<!--")) {
      pos = after(text, pos + 4, "-->");
    } else if (in_subset && at(text, pos, "<?")) {
      pos = after(text, pos + 2, "?>");
    } else if (in_subset && at(text, pos, "<!ENTITY")) {
      throw InputError(file, line_at(text, pos),
                       "entity declarations are not allowed in a Scout config");
    } else if (!in_subset && c == '[') {
      in_subset = true;
      ++pos;
    } else if (in_subset && c == ']') {
      in_subset = false;
      ++pos;
    } else if (!in_subset && c == '>') {
      return pos + 1;
    } else {
      ++pos;
    }
    if (pos == std::string_view::npos) throw unterminated();
  }
  throw unterminated();
}

}  // namespace

long line_at(std::string_view text, std::size_t offset) {
  const std::size_t end = std::min(offset, text.size());
  return 1 +
         static_cast<long>(std::count(text.begin(), text.begin() + static_cast<long>(end), '\n'));
}

void check_xml_text(std::string_view text, const std::string& file) {
  if (const std::string_view wide = wide_encoding(text); !wide.empty()) {
    throw InputError(file, 1,
                     "the file is " + std::string(wide) +
                         "; Scout reads UTF-8 only (convert it, e.g. with iconv -t UTF-8)");
  }
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    throw InputError(file, line_at(text, nul),
                     "not a text file (it contains a NUL byte); a Scout config is UTF-8 XML");
  }
  if (const std::size_t bad = invalid_utf8(text); bad != std::string_view::npos) {
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[bad]));
    throw InputError(file, line_at(text, bad),
                     std::string("not UTF-8 (byte ") + byte +
                         "); Scout reads UTF-8 only, whatever an encoding declaration says");
  }
  std::size_t pos = at(text, 0, "\xEF\xBB\xBF") ? 3 : 0;
  while (pos < text.size() && is_xml_space(text[pos])) ++pos;
  if (pos == text.size()) throw InputError(file, line_at(text, pos), "the file is empty");
  if (text[pos] != '<') {
    throw InputError(file, line_at(text, pos), "not an XML file: expected '<' at the start");
  }
}

void blank_doctype(std::string& text, const std::string& file) {
  const std::string_view view = text;
  std::size_t pos = at(view, 0, "\xEF\xBB\xBF") ? 3 : 0;
  bool seen = false;
  // The prolog: white space, comments, processing instructions and one document type
  // declaration, before the document element.
  while (pos < view.size()) {
    if (is_xml_space(view[pos])) {
      ++pos;
    } else if (at(view, pos, "<!--")) {
      pos = after(view, pos + 4, "-->");
    } else if (at(view, pos, "<?")) {
      pos = after(view, pos + 2, "?>");
    } else if (at(view, pos, kDoctype)) {
      if (seen) {
        throw InputError(file, line_at(view, pos), "only one <!DOCTYPE declaration is allowed");
      }
      seen = true;
      const std::size_t end = doctype_end(view, pos, file);
      for (std::size_t k = pos; k < end; ++k) {
        if (text[k] != '\n' && text[k] != '\r') text[k] = ' ';
      }
      pos = end;
    } else {
      break;
    }
    // An unterminated comment or processing instruction: libxml2 will report it.
    if (pos == std::string_view::npos) break;
  }
}

std::vector<StartTag> scan_start_tags(std::string_view text) {
  std::vector<StartTag> tags;
  long line = 1;
  std::size_t pos = 0;
  // Moves to `to` (clamped to the end), counting the line breaks passed.
  const auto advance = [&](std::size_t to) {
    to = std::min(to, text.size());
    line += static_cast<long>(std::count(text.begin() + static_cast<long>(pos),
                                         text.begin() + static_cast<long>(to), '\n'));
    pos = to;
  };
  const auto skip_past = [&](std::string_view terminator) {
    advance(after(text, pos, terminator));
  };
  const auto is_name_end = [](char c) {
    return is_xml_space(c) || c == '/' || c == '>' || c == '=';
  };
  while (pos < text.size()) {
    const std::size_t lt = text.find('<', pos);
    if (lt == std::string_view::npos) break;
    advance(lt);
    if (at(text, pos, "<!--")) {
      skip_past("-->");
    } else if (at(text, pos, "<![CDATA[")) {
      skip_past("]]>");
    } else if (at(text, pos, "<?")) {
      skip_past("?>");
    } else if (at(text, pos, "<!") || at(text, pos, "</")) {
      skip_past(">");
    } else {
      StartTag tag;
      tag.line = line;
      advance(pos + 1);
      while (pos < text.size() && !is_name_end(text[pos])) advance(pos + 1);
      for (;;) {
        while (pos < text.size() && is_xml_space(text[pos])) advance(pos + 1);
        if (pos >= text.size() || text[pos] == '/' || text[pos] == '>') break;
        const std::size_t name_start = pos;
        while (pos < text.size() && !is_name_end(text[pos])) advance(pos + 1);
        tag.attributes.emplace_back(std::string(text.substr(name_start, pos - name_start)), line);
        while (pos < text.size() && text[pos] != '"' && text[pos] != '\'') advance(pos + 1);
        if (pos >= text.size()) break;
        advance(after_literal(text, pos));
      }
      tags.push_back(std::move(tag));
      skip_past(">");
    }
  }
  return tags;
}

}  // namespace scout::io
