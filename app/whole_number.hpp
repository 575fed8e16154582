#pragma once
// Option values that count something (threads, iterations, samples, faces). CLI11 alone reads "010" as 8,
// "-4294967295" as 1 for an unsigned target, and answers "-1" for an int it then range-checks with an
// unreadable message; these validators accept decimal digits only and name what was expected.

#include <charconv>
#include <cstdint>
#include <limits>
#include <string>

#include <CLI/CLI.hpp>

namespace mesh567::app {

//! Accepts a whole number from `minimum` to `maximum` written in decimal digits, normalised so that
//! CLI11's own conversion reads the same number. The error reads "expected a whole number of <what>,
//! <minimum> or more<note>, got '<value>'", with the maximum added when the value is above it.
inline CLI::Validator whole_number(const std::string& what, const std::string& note = {}, std::uint64_t minimum = 0,
                                   std::uint64_t maximum = std::numeric_limits<std::uint32_t>::max()) {
  return CLI::Validator(
      [what, note, minimum, maximum](std::string& value) -> std::string {
        std::uint64_t number = 0;
        const char* end = value.data() + value.size();
        const auto [stop, error] = std::from_chars(value.data(), end, number);
        const bool readable = !value.empty() && error == std::errc{} && stop == end;
        if (!readable || number < minimum || number > maximum) {
          const std::string ceiling =
              readable && number > maximum ? " and at most " + std::to_string(maximum) : std::string();
          return "expected a whole number of " + what + ", " + std::to_string(minimum) + " or more" + ceiling + note +
                 ", got '" + value + "'";
        }
        value = std::to_string(number);
        return {};
      },
      "INTEGER");
}

}  // namespace mesh567::app
