#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "io/error.h"
#include "io/xml_text.h"

// The io layer's only contact with libxml2: reading a Scout XML file safely and walking it.

struct _xmlDoc;
struct _xmlNode;

namespace scout::io {

/// The largest file the loader reads, bytes.
inline constexpr std::size_t kMaxXmlFileBytes = std::size_t{16} << 20;
/// The most attributes one element of a Scout XML file may have (its DTDs declare at most 5).
inline constexpr std::size_t kMaxAttributesPerElement = 64;

/// A file that could not be opened or read (missing, a directory, no permission). Its line is
/// 0; a referring file rethrows it at the line that names the file.
class UnreadableFile : public InputError {
 public:
  UnreadableFile(std::string file, const std::string& reason)
      : InputError(std::move(file), 0, reason) {}
};

/// The whole content of `path`. Throws UnreadableFile, or InputError when the file is larger
/// than kMaxXmlFileBytes.
std::string read_capped_file(const std::string& path);

class XmlDocument;

/// A read-only view of one element of an XmlDocument (valid while the document lives).
class XmlElement {
 public:
  std::string_view name() const;
  /// Line of the element's start tag ('<').
  long line() const;
  /// The attribute's value as written, or nullopt when absent.
  std::optional<std::string> attribute(const char* attribute_name) const;
  /// Line where the attribute is written (the element's line when absent).
  long attribute_line(std::string_view attribute_name) const;
  /// The concatenated text content.
  std::string text() const;
  /// The element children, in document order.
  std::vector<XmlElement> children() const;
  /// The first element child called `child_name`, or nullopt.
  std::optional<XmlElement> child(std::string_view child_name) const;

 private:
  friend class XmlDocument;
  XmlElement(const XmlDocument* doc, const _xmlNode* node) : doc_(doc), node_(node) {}
  const StartTag* tag() const;

  const XmlDocument* doc_;
  const _xmlNode* node_;
};

/// A parsed and validated Scout XML document.
class XmlDocument {
 public:
  XmlDocument(XmlDocument&&) noexcept;
  XmlDocument& operator=(XmlDocument&&) noexcept;
  ~XmlDocument();

  /// The path it was read from, as used in error messages.
  const std::string& path() const { return path_; }
  XmlElement root() const;

  /// Parses `text` (the content of `path`) with libxml2 and validates it against Scout's
  /// built-in DTD (config_dtd()), never against one the file names; its document element must
  /// be `root_name`. No network, no external entities, no DTD loading; a `<!DOCTYPE>` in the
  /// file is blanked out first. Throws InputError with the first problem and its line.
  static XmlDocument parse(const std::string& path, std::string text, std::string_view root_name);

 private:
  friend class XmlElement;
  XmlDocument(std::string path, _xmlDoc* doc);

  std::string path_;
  _xmlDoc* doc_ = nullptr;
  std::unordered_map<const _xmlNode*, StartTag> tags_;
};

}  // namespace scout::io
