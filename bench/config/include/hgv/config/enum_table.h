#pragma once
// Names of a config enum, both ways: Parse("name") for the loaders (its error lists every allowed
// name) and Name(value) for the writers and the ToString functions, so that a name is spelt in
// exactly one place.

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hgv::config {

template <typename E>
class EnumTable {
 public:
  EnumTable(std::initializer_list<std::pair<E, const char*>> entries) : entries_(entries) {}

  std::optional<E> Find(std::string_view name) const {
    for (const auto& [value, text] : entries_) {
      if (name == text) return value;
    }
    return std::nullopt;
  }
  // "?" for a value outside the table (a cast from a bad integer).
  const char* Name(E value) const {
    for (const auto& [entry, text] : entries_) {
      if (entry == value) return text;
    }
    return "?";
  }
  // "a, b, c": for error messages.
  std::string Names() const {
    std::string list;
    for (const auto& entry : entries_)
      list += (list.empty() ? "" : ", ") + std::string(entry.second);
    return list;
  }

 private:
  std::vector<std::pair<E, const char*>> entries_;
};

}  // namespace hgv::config
