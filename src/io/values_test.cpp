#include "io/values.h"

#include <gtest/gtest.h>

#include <clocale>
#include <limits>

namespace scout::io {
namespace {

TEST(ParseFinite, WholeTrimmedFiniteNumbersOnly) {
  EXPECT_EQ(parse_finite("2"), 2.0);
  EXPECT_EQ(parse_finite(" \t\n0.05\r\n"), 0.05);
  EXPECT_EQ(parse_finite("-1e3"), -1000.0);
  EXPECT_EQ(parse_finite(".5"), 0.5);
  for (const char* bad :
       {"", " ", "nan", "inf", "-inf", "1e400", "0x1p3", "1,5", "1.5.", "+1", "2 m", "1 2"}) {
    EXPECT_EQ(parse_finite(bad), std::nullopt) << bad;
  }
}

TEST(ParseFinite, IgnoresTheLocale) {
  // A decimal-comma locale must not change what "0.05" means (std::from_chars is C-locale).
  if (std::setlocale(LC_NUMERIC, "de_DE.UTF-8") == nullptr) GTEST_SKIP() << "no de_DE locale";
  EXPECT_EQ(parse_finite("0.05"), 0.05);
  EXPECT_EQ(parse_finite("0,05"), std::nullopt);
  std::setlocale(LC_NUMERIC, "C");
}

TEST(ParseIntegers, RangeAndSyntax) {
  EXPECT_EQ(parse_int64(" 42 "), 42);
  EXPECT_EQ(parse_int64("-7"), -7);
  EXPECT_EQ(parse_int64("1.0"), std::nullopt);
  EXPECT_EQ(parse_int64("9223372036854775808"), std::nullopt);
  EXPECT_EQ(parse_uint64("18446744073709551615"), std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(parse_uint64("18446744073709551616"), std::nullopt);
  EXPECT_EQ(parse_uint64("-1"), std::nullopt);
}

TEST(Quote, ShortOneLineAndEscaped) {
  EXPECT_EQ(quote("nan"), "\"nan\"");
  EXPECT_EQ(quote("a\"b\\c\nd\x01"), "\"a\\\"b\\\\c\\nd\\x01\"");
  EXPECT_EQ(quote(std::string(50, 'x')), "\"" + std::string(40, 'x') + "…\"");
  // 39 ASCII bytes and a two-byte character across the cut: the character is dropped whole.
  EXPECT_EQ(quote(std::string(39, 'x') + "éé"), "\"" + std::string(39, 'x') + "…\"");
}

TEST(ResolveBeside, RelativeToTheReferringFilesFolder) {
  EXPECT_EQ(resolve_beside("configs/seed-suite.xml", "example.xml"), "configs/example.xml");
  EXPECT_EQ(resolve_beside("configs/environments/a.xml", "../b.xml"), "configs/b.xml");
  EXPECT_EQ(resolve_beside("suite.xml", "x/./y.xml"), "x/y.xml");
  EXPECT_EQ(resolve_beside("configs/s.xml", "/abs/c.xml"), "/abs/c.xml");
}

}  // namespace
}  // namespace scout::io
