#include "io/xml.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <new>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/valid.h>
#include <libxml/xmlerror.h>

#include "io/config.h"
#include "io/suite.h"
#include "io/values.h"
#include "io/xml_text.h"

namespace scout::io {

namespace {

/// Refuses every external entity, DTD or other resource libxml2 might try to load. With the
/// options used here nothing asks; this is the second line of defence.
xmlParserInputPtr refuse_external_entity(const char* /*url*/, const char* /*id*/,
                                         xmlParserCtxtPtr /*ctxt*/) {
  return nullptr;
}

/// Initialises libxml2 once per process (xmlInitParser is not safe to race) and installs the
/// refusing entity loader, which is process-wide.
void init_libxml2() {
  static std::once_flag once;
  std::call_once(once, [] {
    xmlInitParser();
    xmlSetExternalEntityLoader(refuse_external_entity);
  });
}

struct XmlProblem {
  int code = 0;
  long line = 0;
  const void* node = nullptr;
  std::string message;
};

/// libxml2's message on one line: white space runs collapsed, no trailing newline.
std::string one_line(const char* message) {
  std::string out;
  bool space = false;
  for (const char* p = message != nullptr ? message : ""; *p != '\0'; ++p) {
    const char c = *p;
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t') {
      space = !out.empty();
    } else {
      if (space) out += ' ';
      space = false;
      out += c;
    }
  }
  return out.empty() ? "malformed XML" : out;
}

/// Collects libxml2's errors on this thread while it lives (libxml2 keeps its structured error
/// handler per thread), so nothing is printed and the first error can be reported.
class ErrorCollector {
 public:
  ErrorCollector()
      : previous_handler_(xmlStructuredError), previous_context_(xmlStructuredErrorContext) {
    xmlSetStructuredErrorFunc(this, &ErrorCollector::collect);
  }
  ~ErrorCollector() { xmlSetStructuredErrorFunc(previous_context_, previous_handler_); }
  ErrorCollector(const ErrorCollector&) = delete;
  ErrorCollector& operator=(const ErrorCollector&) = delete;

  const std::vector<XmlProblem>& problems() const { return problems_; }
  void clear() { problems_.clear(); }

 private:
  static void collect(void* self, xmlErrorPtr error) {
    if (error == nullptr || error->level < XML_ERR_ERROR) return;  // warnings do not fail a load
    auto* collector = static_cast<ErrorCollector*>(self);
    collector->problems_.push_back(
        XmlProblem{error->code, error->line, error->node, one_line(error->message)});
  }

  xmlStructuredErrorFunc previous_handler_;
  void* previous_context_;
  std::vector<XmlProblem> problems_;
};

struct ParserCtxtFree {
  void operator()(xmlParserCtxt* ctxt) const { xmlFreeParserCtxt(ctxt); }
};
struct DocFree {
  void operator()(xmlDoc* doc) const { xmlFreeDoc(doc); }
};
struct DtdFree {
  void operator()(xmlDtd* dtd) const { xmlFreeDtd(dtd); }
};
struct ValidCtxtFree {
  void operator()(xmlValidCtxt* ctxt) const { xmlFreeValidCtxt(ctxt); }
};
struct XmlCharFree {
  void operator()(xmlChar* text) const { xmlFree(text); }
};

std::string take_string(xmlChar* text) {
  const std::unique_ptr<xmlChar, XmlCharFree> owned(text);
  return owned ? std::string(reinterpret_cast<const char*>(owned.get())) : std::string();
}

/// Scout's DTD, parsed from the built-in text. Parsed per document, because validation caches
/// compiled content models inside the DTD, so one DTD must not be shared between threads.
std::unique_ptr<xmlDtd, DtdFree> builtin_dtd() {
  const std::string text = std::string(config_dtd()) + std::string(suite_dtd());
  xmlParserInputBufferPtr input = xmlParserInputBufferCreateMem(
      text.data(), static_cast<int>(text.size()), XML_CHAR_ENCODING_UTF8);
  if (input == nullptr) throw std::bad_alloc();
  std::unique_ptr<xmlDtd, DtdFree> dtd(xmlIOParseDTD(nullptr, input, XML_CHAR_ENCODING_UTF8));
  if (!dtd) throw std::logic_error("Scout's built-in DTD does not parse");
  return dtd;
}

void collect_elements(const xmlNode* node, std::vector<const xmlNode*>& out) {
  for (; node != nullptr; node = node->next) {
    if (node->type != XML_ELEMENT_NODE) continue;
    out.push_back(node);
    collect_elements(node->children, out);
  }
}

/// Why a file that is not a regular file is not read, naming what it is.
std::string not_regular(mode_t mode) {
  const char* what = S_ISFIFO(mode)   ? "a FIFO"
                     : S_ISCHR(mode)  ? "a character device"
                     : S_ISBLK(mode)  ? "a block device"
                     : S_ISSOCK(mode) ? "a socket"
                                      : "not a regular file";
  return std::string("is ") + what + "; only regular files are read";
}

/// Closes a file descriptor when it goes out of scope.
struct ClosingFd {
  int fd;
  ~ClosingFd() { ::close(fd); }
};

InputError too_large(const std::string& path) {
  return InputError(path, 0,
                    "the file is larger than " + std::to_string(kMaxXmlFileBytes >> 20) +
                        " MiB, the most a Scout XML file may be");
}

/// The validity problem to report: the first, unless an unknown element comes later, which
/// explains the content-model error of its parent better than the parent's message does.
const XmlProblem& reported(const std::vector<XmlProblem>& problems) {
  for (const XmlProblem& p : problems) {
    if (p.code == XML_DTD_UNKNOWN_ELEM) return p;
  }
  return problems.front();
}

constexpr int kParseOptions = XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING |
                              XML_PARSE_BIG_LINES | XML_PARSE_IGNORE_ENC | XML_PARSE_NOCDATA;

/// What to do instead, when a document of another kind is given where `expected` is wanted.
std::string document_hint(std::string_view expected, std::string_view found) {
  if (expected == "root" && found == "suite")
    return ": a suite runs with scout batch SUITE --db FILE";
  if (expected == "root" && found == "environment")
    return ": an environment file is named by a config's <environment file=\"…\"/>";
  return "";
}

}  // namespace

std::string read_capped_file(const std::string& path) {
  // Only regular files: a FIFO would block the read forever and a device never ends. Checked
  // before opening (opening some devices has effects) and again on the open descriptor.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int err = errno;
    throw UnreadableFile(path, "cannot open: " + std::generic_category().message(err));
  }
  if (S_ISDIR(st.st_mode)) throw UnreadableFile(path, "is a directory");
  if (!S_ISREG(st.st_mode)) throw UnreadableFile(path, not_regular(st.st_mode));
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    const int err = errno;
    throw UnreadableFile(path, "cannot open: " + std::generic_category().message(err));
  }
  const ClosingFd closer{fd};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    throw UnreadableFile(path, not_regular(st.st_mode));
  }
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      throw UnreadableFile(path, "cannot read: " + std::generic_category().message(err));
    }
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > kMaxXmlFileBytes) throw too_large(path);
  }
  return text;
}

XmlDocument::XmlDocument(std::string path, _xmlDoc* doc) : path_(std::move(path)), doc_(doc) {}

XmlDocument::XmlDocument(XmlDocument&& other) noexcept
    : path_(std::move(other.path_)),
      doc_(std::exchange(other.doc_, nullptr)),
      tags_(std::move(other.tags_)) {}

XmlDocument& XmlDocument::operator=(XmlDocument&& other) noexcept {
  if (this != &other) {
    if (doc_ != nullptr) xmlFreeDoc(doc_);
    path_ = std::move(other.path_);
    doc_ = std::exchange(other.doc_, nullptr);
    tags_ = std::move(other.tags_);
  }
  return *this;
}

XmlDocument::~XmlDocument() {
  if (doc_ != nullptr) xmlFreeDoc(doc_);
}

XmlElement XmlDocument::root() const {
  return XmlElement(this, xmlDocGetRootElement(doc_));
}

XmlDocument XmlDocument::parse(const std::string& path, std::string text,
                               std::string_view root_name) {
  if (text.size() > kMaxXmlFileBytes) throw too_large(path);
  check_xml_text(text, path);
  blank_doctype(text, path);
  // libxml2 checks an element's attributes for duplicates pairwise: 100,000 attributes on one
  // element took half a minute. A linear scan refuses such a file before libxml2 sees it.
  for (const StartTag& tag : scan_start_tags(text)) {
    if (tag.attributes.size() > kMaxAttributesPerElement) {
      throw InputError(path, tag.line,
                       "an element has " + std::to_string(tag.attributes.size()) +
                           " attributes; at most " + std::to_string(kMaxAttributesPerElement) +
                           " are allowed");
    }
  }
  init_libxml2();
  ErrorCollector errors;

  // 1. Well-formedness: libxml2 parses the text with the document type declaration blanked.
  const std::unique_ptr<xmlParserCtxt, ParserCtxtFree> ctxt(xmlNewParserCtxt());
  if (!ctxt) throw std::bad_alloc();
  std::unique_ptr<xmlDoc, DocFree> doc(xmlCtxtReadMemory(ctxt.get(), text.data(),
                                                         static_cast<int>(text.size()),
                                                         path.c_str(), "UTF-8", kParseOptions));
  if (!errors.problems().empty()) {
    const XmlProblem& first = errors.problems().front();
    throw InputError(path, std::max(first.line, 1L), first.message);
  }
  if (!doc || xmlDocGetRootElement(doc.get()) == nullptr) {
    throw InputError(path, 1, "not well-formed XML");
  }
  XmlDocument result(path, doc.release());

  // 2. Where each element and attribute starts, for exact lines in later messages.
  std::vector<const xmlNode*> elements;
  collect_elements(xmlDocGetRootElement(result.doc_), elements);
  std::vector<StartTag> tags = scan_start_tags(text);
  if (tags.size() == elements.size()) {
    for (std::size_t k = 0; k < tags.size(); ++k) {
      result.tags_.emplace(elements[k], std::move(tags[k]));
    }
  }

  // 3. The document element, then validity against the built-in DTD.
  const XmlElement root = result.root();
  if (root.name() != root_name) {
    throw InputError(path, root.line(),
                     "the document element must be " + element_tag(root_name) + ", found " +
                         element_tag(root.name()) + document_hint(root_name, root.name()));
  }
  const auto dtd = builtin_dtd();
  const std::unique_ptr<xmlValidCtxt, ValidCtxtFree> valid(xmlNewValidCtxt());
  if (!valid) throw std::bad_alloc();
  valid->error = nullptr;  // everything goes to the collector
  valid->warning = nullptr;
  errors.clear();
  const int ok = xmlValidateDtd(valid.get(), result.doc_, dtd.get());
  if (ok == 1 && errors.problems().empty()) return result;
  if (errors.problems().empty()) {
    throw InputError(path, root.line(), "the document does not match Scout's DTD");
  }
  const XmlProblem& problem = reported(errors.problems());
  long line = problem.line;
  if (const auto it = result.tags_.find(static_cast<const xmlNode*>(problem.node));
      it != result.tags_.end()) {
    line = it->second.line;
  }
  throw InputError(path, std::max(line, 1L), problem.message);
}

std::string_view XmlElement::name() const {
  return reinterpret_cast<const char*>(node_->name);
}

const StartTag* XmlElement::tag() const {
  const auto it = doc_->tags_.find(node_);
  return it == doc_->tags_.end() ? nullptr : &it->second;
}

long XmlElement::line() const {
  if (const StartTag* t = tag()) return t->line;
  return xmlGetLineNo(node_);
}

std::optional<std::string> XmlElement::attribute(const char* attribute_name) const {
  xmlChar* value = xmlGetNoNsProp(node_, reinterpret_cast<const xmlChar*>(attribute_name));
  if (value == nullptr) return std::nullopt;
  return take_string(value);
}

long XmlElement::attribute_line(std::string_view attribute_name) const {
  if (const StartTag* t = tag()) {
    for (const auto& [attr, attr_line] : t->attributes) {
      if (attr == attribute_name) return attr_line;
    }
  }
  return line();
}

std::string XmlElement::text() const {
  return take_string(xmlNodeGetContent(node_));
}

std::vector<XmlElement> XmlElement::children() const {
  std::vector<XmlElement> out;
  for (const xmlNode* c = node_->children; c != nullptr; c = c->next) {
    if (c->type == XML_ELEMENT_NODE) out.push_back(XmlElement(doc_, c));
  }
  return out;
}

std::optional<XmlElement> XmlElement::child(std::string_view child_name) const {
  for (const xmlNode* c = node_->children; c != nullptr; c = c->next) {
    if (c->type == XML_ELEMENT_NODE && reinterpret_cast<const char*>(c->name) == child_name) {
      return XmlElement(doc_, c);
    }
  }
  return std::nullopt;
}

}  // namespace scout::io
