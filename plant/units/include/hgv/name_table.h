#pragma once
// One table per enum, read both ways: the word for a value (reports, logs, command lines) and the
// value for a word (parsing). A single table keeps the two directions from drifting apart, which a
// switch for names and an if-chain for parsing cannot.
//
//   constexpr std::array<hgv::NamedValue<Color>, 2> kColorNames{{{Color::kRed, "red"}, ...}};
//   hgv::NameIn(kColorNames, Color::kRed)    -> "red"
//   hgv::ParseIn(kColorNames, "red")         -> Color::kRed (std::nullopt for an unknown word)

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace hgv {

template <typename Enum>
struct NamedValue {
  Enum value;
  const char* name;
};

// The word of `value`, or `fallback` if the table has no such value (a value cast from a number).
template <typename Enum, std::size_t N>
constexpr const char* NameIn(const std::array<NamedValue<Enum>, N>& table, Enum value,
                             const char* fallback = "unknown") {
  for (const NamedValue<Enum>& entry : table) {
    if (entry.value == value) return entry.name;
  }
  return fallback;
}

// The value of `word`, or std::nullopt if no entry has that word.
template <typename Enum, std::size_t N>
constexpr std::optional<Enum> ParseIn(const std::array<NamedValue<Enum>, N>& table,
                                      std::string_view word) {
  for (const NamedValue<Enum>& entry : table) {
    if (word == entry.name) return entry.value;
  }
  return std::nullopt;
}

// "a, b, c": the words of the table, for an error message that lists what would be accepted.
template <typename Enum, std::size_t N>
std::string WordsOf(const std::array<NamedValue<Enum>, N>& table) {
  std::string words;
  for (const NamedValue<Enum>& entry : table) {
    words += (words.empty() ? "" : ", ") + std::string(entry.name);
  }
  return words;
}

}  // namespace hgv
