// port/host/text: user values in messages are cut and escaped; JSON strings
// never make the writer throw, whatever the bytes.
#include "port/host/text.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

namespace namo::port::host {
namespace {

TEST(Text, PrintableKeepsUtf8AndEscapesControlAndInvalidBytes) {
  EXPECT_EQ(printable("chair"), "chair");
  EXPECT_EQ(printable("caf\xc3\xa9"), "caf\xc3\xa9");
  EXPECT_EQ(printable("a\x01" "b\n"), "a\\x01b\\x0a");
  EXPECT_EQ(printable("ok\xff\xfe"), "ok\\xff\\xfe");
  EXPECT_EQ(printable("\xc3"), "\\xc3");               // a lead byte alone
  EXPECT_EQ(printable("\xe0\x80\x80"), "\\xe0\\x80\\x80");  // overlong
  EXPECT_EQ(printable("\xed\xa0\x80"), "\\xed\\xa0\\x80");  // a surrogate
}

TEST(Text, LongValuesAreCutWithTheirSize) {
  const std::string mb(1048576, 'a');
  const std::string shown = inQuotes(mb);
  EXPECT_EQ(shown, "'" + std::string(kMaxEchoBytes, 'a') + "... (1048576 bytes)'");
  // Never half a character at the cut.
  const std::string accents = std::string(39, 'x') + "\xc3\xa9" + "tail";
  EXPECT_EQ(printable(accents), std::string(39, 'x') + "... (45 bytes)");
}

TEST(Text, Utf8Validation) {
  EXPECT_TRUE(isValidUtf8(""));
  EXPECT_TRUE(isValidUtf8("table \xe2\x82\xac \xf0\x9f\xaa\x91"));
  EXPECT_FALSE(isValidUtf8("\xff"));
  EXPECT_FALSE(isValidUtf8("\xc0\xaf"));          // overlong '/'
  EXPECT_FALSE(isValidUtf8("\xf4\x90\x80\x80"));  // above U+10FFFF
  EXPECT_FALSE(isValidUtf8("\xe2\x82"));          // cut short
}

TEST(Text, JsonStringNeverThrowsAndRoundTripsValidText) {
  std::string bad = "box\xff\xc3";
  std::string literal;
  EXPECT_NO_THROW(literal = jsonString(bad));
  const nlohmann::json back = nlohmann::json::parse(literal);
  EXPECT_EQ(back.get<std::string>(), "box\xef\xbf\xbd\xef\xbf\xbd");  // U+FFFD for each bad byte
  EXPECT_EQ(nlohmann::json::parse(jsonString("tab\t\"quote\"")).get<std::string>(), "tab\t\"quote\"");
}

}  // namespace
}  // namespace namo::port::host
