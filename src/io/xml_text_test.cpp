#include "io/xml_text.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "io/error.h"

namespace scout::io {
namespace {

long error_line(std::string text) {
  try {
    blank_doctype(text, "f.xml");
  } catch (const InputError& e) {
    return e.line();
  }
  return -1;
}

TEST(LineAt, CountsLineFeeds) {
  EXPECT_EQ(line_at("a\nb\r\nc", 0), 1);
  EXPECT_EQ(line_at("a\nb\r\nc", 2), 2);
  EXPECT_EQ(line_at("a\nb\r\nc", 5), 3);
  EXPECT_EQ(line_at("a\n", 99), 2);
}

TEST(BlankDoctype, KeepsEveryLineBreakAndEverythingElse) {
  std::string text =
      "\xEF\xBB\xBF<?xml version=\"1.0\"?>\n<!-- c -->\n<!DOCTYPE root SYSTEM \"a>b\" [\r\n"
      "<!ELEMENT root ANY>\n<!-- ]> -->\n<!ATTLIST root a CDATA ']>'>\n<?pi ]> ?>\n]  >\n<root/>";
  const std::string before = text;
  blank_doctype(text, "f.xml");
  ASSERT_EQ(text.size(), before.size());
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'),
            std::count(before.begin(), before.end(), '\n'));
  EXPECT_EQ(text.find("DOCTYPE"), std::string::npos);
  EXPECT_EQ(text.find("ELEMENT"), std::string::npos);
  EXPECT_NE(text.find("<?xml version=\"1.0\"?>\n<!-- c -->\n"), std::string::npos);
  EXPECT_EQ(text.substr(text.size() - 8), "\n<root/>");
  EXPECT_NE(text.find("\r\n"), std::string::npos);
}

TEST(BlankDoctype, LeavesAFileWithoutDoctypeAlone) {
  std::string text = "<root><!DOCTYPE x></root>";
  blank_doctype(text, "f.xml");
  EXPECT_EQ(text, "<root><!DOCTYPE x></root>");
}

TEST(BlankDoctype, RefusesEntityDeclarationsAtTheirLine) {
  EXPECT_EQ(error_line("<!DOCTYPE r [\n\n  <!ENTITY a \"b\">\n]>\n<r/>"), 3);
  EXPECT_EQ(error_line("<!DOCTYPE r [<!ENTITY % p SYSTEM \"http://x/\">]><r/>"), 1);
  // Not declarations: inside a comment or a literal.
  EXPECT_EQ(
      error_line("<!DOCTYPE r [<!-- <!ENTITY a 'b'> --><!ATTLIST r a CDATA '<!ENTITY'>]><r/>"), -1);
}

TEST(BlankDoctype, RefusesASecondDoctypeAndAnUnterminatedOne) {
  EXPECT_EQ(error_line("<!DOCTYPE r>\n<!DOCTYPE r>\n<r/>"), 2);
  EXPECT_EQ(error_line("\n<!DOCTYPE r [ <!ELEMENT r ANY>\n<r/>"), 2);
  EXPECT_EQ(error_line("<!DOCTYPE r SYSTEM \"unclosed>\n<r/>"), 1);
}

TEST(CheckXmlText, AcceptsUtf8XmlOnly) {
  EXPECT_NO_THROW(check_xml_text("\xEF\xBB\xBF \n<r/>", "f.xml"));
  EXPECT_THROW(check_xml_text(std::string("<r>\0</r>", 8), "f.xml"), InputError);
  EXPECT_THROW(check_xml_text("\xFF\xFE<\x00", "f.xml"), InputError);
  EXPECT_THROW(check_xml_text("Lo\xA7\x94", "f.xml"), InputError);  // EBCDIC "<?xm"
  EXPECT_THROW(check_xml_text("   ", "f.xml"), InputError);
}

TEST(ScanStartTags, FindsTagsAndAttributeLinesInDocumentOrder) {
  const std::string text =
      "<?xml version=\"1.0\"?>\n<a x=\"1\"\n   y='>'><!-- <no/> -->\n<![CDATA[<no/>]]>"
      "<b/>\n</a>";
  const std::vector<StartTag> tags = scan_start_tags(text);
  ASSERT_EQ(tags.size(), 2u);
  EXPECT_EQ(tags[0].line, 2);
  ASSERT_EQ(tags[0].attributes.size(), 2u);
  EXPECT_EQ(tags[0].attributes[0], (std::pair<std::string, long>{"x", 2}));
  EXPECT_EQ(tags[0].attributes[1], (std::pair<std::string, long>{"y", 3}));
  EXPECT_EQ(tags[1].line, 4);
  EXPECT_TRUE(tags[1].attributes.empty());
}

TEST(ScanStartTags, SurvivesGarbage) {
  for (const char* junk :
       {"<", "<a", "<a x", "<a x=", "<a x=\"", "<!--", "<![CDATA[", "<?", "<a =\"1\">"}) {
    EXPECT_LE(scan_start_tags(junk).size(), 1u) << junk;
  }
}

}  // namespace
}  // namespace scout::io
