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
#include <iterator>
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
// `table` is any range of NamedValue<Enum>: a constexpr std::array, or config's EnumTable's list.
template <typename Table, typename Enum>
constexpr const char* NameIn(const Table& table, Enum value, const char* fallback = "unknown") {
  for (const auto& entry : table) {
    if (entry.value == value) return entry.name;
  }
  return fallback;
}

// The value of `word`, or std::nullopt if no entry has that word.
template <typename Table>
constexpr auto ParseIn(const Table& table, std::string_view word)
    -> std::optional<decltype(std::begin(table)->value)> {
  for (const auto& entry : table) {
    if (word == entry.name) return entry.value;
  }
  return std::nullopt;
}

// "a, b, c": the words of the table, for an error message that lists what would be accepted.
template <typename Table>
std::string WordsOf(const Table& table) {
  std::string words;
  for (const auto& entry : table) {
    words += (words.empty() ? "" : ", ") + std::string(entry.name);
  }
  return words;
}

}  // namespace hgv
