// The text scanning the readers share: what counts as text when a reader has to tell a text file from
// binary bytes, and how tokens are shown in messages.
#include <gtest/gtest.h>

#include <string>

#include "core/io/text_lines.hpp"

namespace mesh567::io {
namespace {

TEST(FirstNonTextByte, AcceptsAsciiAndWellFormedUtf8) {
  EXPECT_EQ(first_non_text_byte(""), std::nullopt);
  EXPECT_EQ(first_non_text_byte("v 0 0 0\r\n\t# caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80\n"), std::nullopt);
  EXPECT_EQ(first_non_text_byte("\xef\xbb\xbfOFF\n"), std::nullopt);
}

TEST(FirstNonTextByte, NamesNulAndEveryKindOfInvalidUtf8) {
  EXPECT_EQ(first_non_text_byte(std::string("ab\0c", 4)), 2U);
  EXPECT_EQ(first_non_text_byte("a\x80"), 1U);                // a continuation byte alone
  EXPECT_EQ(first_non_text_byte("a\xc0\x80"), 1U);            // overlong NUL
  EXPECT_EQ(first_non_text_byte("a\xe0\x80\x80"), 1U);        // overlong three-byte form
  EXPECT_EQ(first_non_text_byte("a\xed\xa0\x80"), 1U);        // a UTF-16 surrogate
  EXPECT_EQ(first_non_text_byte("a\xf4\x90\x80\x80"), 1U);    // above U+10FFFF
  EXPECT_EQ(first_non_text_byte("a\xf5\x80\x80\x80"), 1U);    // no such lead byte
  EXPECT_EQ(first_non_text_byte("a\xe2\x82z"), 1U);           // a character cut short
  EXPECT_EQ(first_non_text_byte("a\xe2\x82"), 1U);            // ... by the end of the file
  EXPECT_EQ(first_non_text_byte("Latin-1 caf\xe9\n"), 11U);
}

TEST(FirstNonTextByte, LooksOnlyAtTheFirstKilobyte) {
  const std::string text(kTextSniffBytes - 1, 'a');
  EXPECT_EQ(first_non_text_byte(text + "\xe2\x82\xac"), std::nullopt) << "a character cut by the limit is text";
  EXPECT_EQ(first_non_text_byte(text + "a" + std::string(1, '\0')), std::nullopt);
  EXPECT_EQ(first_non_text_byte(text + std::string(1, '\0')), kTextSniffBytes - 1);
}

TEST(LineAt, CountsNewlinesBeforeTheByte) {
  EXPECT_EQ(line_at("", 0), 1U);
  EXPECT_EQ(line_at("a\nb\r\nc", 0), 1U);
  EXPECT_EQ(line_at("a\nb\r\nc", 1), 1U);
  EXPECT_EQ(line_at("a\nb\r\nc", 2), 2U);
  EXPECT_EQ(line_at("a\nb\r\nc", 5), 3U);
}

// Qualified: with a std::string argument, plain quoted() would find std::quoted by argument lookup.
TEST(Quoted, EscapesControlAndHighBytesAndCutsLongTokens) {
  EXPECT_EQ(io::quoted("ok"), "'ok'");
  EXPECT_EQ(io::quoted("\x89PNG\r\n\x1a\n\x7f"), "'\\x89PNG\\x0d\\x0a\\x1a\\x0a\\x7f'");
  EXPECT_EQ(io::quoted("caf\xc3\xa9"), "'caf\\xc3\\xa9'");
  EXPECT_EQ(io::quoted(std::string(50, 'x')), "'" + std::string(40, 'x') + "...'");
}

}  // namespace
}  // namespace mesh567::io
