#pragma once
// Options that name one of a few choices (stages, colour schemes, families). CLI11's CheckedTransformer
// prints its internal table ("value in {decimate->3,...} OR {3,...}") in both the help and the error; this
// validator says in words what it accepts.

#include <algorithm>
#include <cctype>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include <CLI/CLI.hpp>

namespace mesh567::app {

//! Accepts one of the names (any letter case), in the order given, and hands CLI11 the choice's number,
//! which it converts to the enum. The error reads "expected one of a, b or c, got 'value'".
template <typename Enum>
CLI::Validator named_choice(const std::vector<std::pair<std::string, Enum>>& choices) {
  std::string names;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    names += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i].first;
  }
  return CLI::Validator(
      [choices, names](std::string& value) -> std::string {
        std::string lower = value;
        std::transform(lower.begin(), lower.end(), lower.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        for (const auto& [name, choice] : choices) {
          if (name == lower) {
            value = std::to_string(static_cast<std::underlying_type_t<Enum>>(choice));
            return {};
          }
        }
        return "expected one of " + names + ", got '" + value + "'";
      },
      "");
}

//! The names joined by '|', for an option's type name in the help.
template <typename Enum>
std::string choice_names(const std::vector<std::pair<std::string, Enum>>& choices) {
  std::string names;
  for (const auto& [name, choice] : choices) names += (names.empty() ? "" : "|") + name;
  return names;
}

}  // namespace mesh567::app
