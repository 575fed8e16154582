#pragma once
//! Line and token scanning over a whole-file text buffer, shared by the text readers (OBJ, OFF, ASCII PLY,
//! ASCII STL). Nothing here allocates; every view points into the caller's buffer.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace mesh567::io {

//! Splits a buffer into lines ending in "\n" or "\r\n" (a last line without a terminator counts). A UTF-8
//! byte-order mark at the start is skipped. O(1) per byte.
class LineReader {
 public:
  explicit LineReader(std::string_view text);

  //! The next line without its terminator, or nullopt at the end of the buffer.
  std::optional<std::string_view> next();
  //! 1-based number of the line last returned by next() (0 before the first call).
  std::uint64_t line() const noexcept { return line_; }
  //! Byte offset, in the buffer given to the constructor, where the next line starts.
  std::size_t offset() const noexcept { return pos_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::uint64_t line_ = 0;
};

//! Whitespace-separated tokens across lines, knowing the line each token came from. O(1) per byte.
class TokenReader {
 public:
  explicit TokenReader(std::string_view text) : lines_(text) {}

  //! The next token, or nullopt at the end of the buffer.
  std::optional<std::string_view> next();
  //! Drops what is left of the current line (a name after "solid", say).
  void skip_rest_of_line() noexcept { rest_ = {}; }
  //! 1-based line of the token last returned, or of the last line read when at the end.
  std::uint64_t line() const noexcept { return lines_.line(); }

 private:
  LineReader lines_;
  std::string_view rest_;
};

//! True for the blanks that separate tokens on a line: space, tab, CR, form feed, vertical tab.
constexpr bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

//! Removes and returns the first token of `line` (blanks skipped); empty when the line has none left.
std::string_view take_token(std::string_view& line) noexcept;

//! `line` with everything from the first '#' on removed.
std::string_view strip_comment(std::string_view line) noexcept;

//! Parses the whole token as a finite double (a leading '+' is allowed); nullopt for anything else,
//! including "nan", "inf" and values out of a double's range.
std::optional<double> parse_finite_double(std::string_view token) noexcept;

//! Parses the whole token as a signed 64-bit decimal integer (a leading '+' is allowed).
std::optional<std::int64_t> parse_int64(std::string_view token) noexcept;

//! The token in single quotes for an error message, cut to a readable length, with control bytes and bytes
//! from 0x80 up as \xNN: the message is then plain ASCII whatever the file holds.
std::string quoted(std::string_view token);

//! How far first_non_text_byte looks: a text file shows itself within its first kilobyte.
constexpr std::size_t kTextSniffBytes = 1024;

//! The offset of the first NUL or byte that does not belong to valid UTF-8 among the first kTextSniffBytes
//! bytes (a character cut by that limit counts as valid, one cut by the end of the buffer does not), or
//! nullopt when they are text.
std::optional<std::size_t> first_non_text_byte(std::string_view bytes) noexcept;

//! The 1-based line holding byte `offset` of `bytes`. O(offset).
std::uint64_t line_at(std::string_view bytes, std::size_t offset) noexcept;

//! Two lower-case hex digits for an error message ("89" for 0x89).
std::string hex_byte(unsigned char byte);

}  // namespace mesh567::io
