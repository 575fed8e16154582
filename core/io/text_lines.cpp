#include "core/io/text_lines.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

namespace mesh567::io {

namespace {

constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

//! from_chars rejects a leading '+', which many exporters write.
std::string_view without_plus(std::string_view token) noexcept {
  if (token.size() > 1 && token.front() == '+' && token[1] != '-' && token[1] != '+') {
    token.remove_prefix(1);
  }
  return token;
}

}  // namespace

LineReader::LineReader(std::string_view text) : text_(text) {
  if (text_.substr(0, kUtf8Bom.size()) == kUtf8Bom) {
    pos_ = kUtf8Bom.size();
  }
}

std::optional<std::string_view> LineReader::next() {
  if (pos_ >= text_.size()) {
    return std::nullopt;
  }
  const char* begin = text_.data() + pos_;
  const std::size_t left = text_.size() - pos_;
  const auto* newline = static_cast<const char*>(std::memchr(begin, '\n', left));
  std::size_t length = newline != nullptr ? static_cast<std::size_t>(newline - begin) : left;
  pos_ += newline != nullptr ? length + 1 : length;
  if (length > 0 && begin[length - 1] == '\r') {
    --length;
  }
  ++line_;
  return std::string_view(begin, length);
}

std::optional<std::string_view> TokenReader::next() {
  for (;;) {
    const std::string_view token = take_token(rest_);
    if (!token.empty()) {
      return token;
    }
    const std::optional<std::string_view> line = lines_.next();
    if (!line) {
      return std::nullopt;
    }
    rest_ = *line;
  }
}

std::string_view take_token(std::string_view& line) noexcept {
  std::size_t begin = 0;
  while (begin < line.size() && is_blank(line[begin])) {
    ++begin;
  }
  std::size_t end = begin;
  while (end < line.size() && !is_blank(line[end])) {
    ++end;
  }
  const std::string_view token = line.substr(begin, end - begin);
  line.remove_prefix(end);
  return token;
}

std::string_view strip_comment(std::string_view line) noexcept {
  const std::size_t hash = line.find('#');
  return hash == std::string_view::npos ? line : line.substr(0, hash);
}

std::optional<double> parse_finite_double(std::string_view token) noexcept {
  token = without_plus(token);
  double value = 0.0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

std::optional<std::int64_t> parse_int64(std::string_view token) noexcept {
  token = without_plus(token);
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size()) {
    return std::nullopt;
  }
  return value;
}

std::string hex_byte(unsigned char byte) {
  constexpr std::string_view kHex = "0123456789abcdef";
  return {kHex[byte >> 4U], kHex[byte & 0xfU]};
}

std::string quoted(std::string_view token) {
  constexpr std::size_t kShown = 40;
  std::string text = "'";
  // Control bytes would garble a terminal, and bytes from 0x80 up are invalid UTF-8 on their own (and cut
  // at kShown even when valid); all are shown as \xNN instead.
  for (const char c : token.substr(0, kShown)) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20U || byte >= 0x7fU) {
      text += "\\x";
      text += hex_byte(byte);
    } else {
      text += c;
    }
  }
  if (token.size() > kShown) {
    text += "...";
  }
  return text + "'";
}

std::uint64_t line_at(std::string_view bytes, std::size_t offset) noexcept {
  const std::string_view before = bytes.substr(0, offset);
  return 1 + static_cast<std::uint64_t>(std::count(before.begin(), before.end(), '\n'));
}

std::optional<std::size_t> first_non_text_byte(std::string_view bytes) noexcept {
  const std::size_t end = std::min(bytes.size(), kTextSniffBytes);
  std::size_t i = 0;
  while (i < end) {
    const auto lead = static_cast<unsigned char>(bytes[i]);
    if (lead == 0) {
      return i;
    }
    if (lead < 0x80U) {
      ++i;
      continue;
    }
    // The ranges of RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF.
    std::size_t length = 0;
    unsigned second_low = 0x80U;
    unsigned second_high = 0xbfU;
    if (lead >= 0xc2U && lead <= 0xdfU) {
      length = 2;
    } else if (lead >= 0xe0U && lead <= 0xefU) {
      length = 3;
      second_low = lead == 0xe0U ? 0xa0U : 0x80U;
      second_high = lead == 0xedU ? 0x9fU : 0xbfU;
    } else if (lead >= 0xf0U && lead <= 0xf4U) {
      length = 4;
      second_low = lead == 0xf0U ? 0x90U : 0x80U;
      second_high = lead == 0xf4U ? 0x8fU : 0xbfU;
    } else {
      return i;
    }
    for (std::size_t k = 1; k < length; ++k) {
      if (i + k >= bytes.size()) {
        return i;
      }
      if (i + k >= end) {
        return std::nullopt;
      }
      const auto next = static_cast<unsigned char>(bytes[i + k]);
      if (next < (k == 1 ? second_low : 0x80U) || next > (k == 1 ? second_high : 0xbfU)) {
        return i;
      }
    }
    i += length;
  }
  return std::nullopt;
}

}  // namespace mesh567::io
