#pragma once
// Names of a config enum, both ways: Find("name") for the loaders (Names() lists every allowed
// name for the error) and Name(value) for the writers and the ToString functions, so that a name
// is spelt in exactly one place. The lookups are hgv/name_table.h's, which the CAN and actuator
// enums use too.

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hgv/name_table.h"

namespace hgv::config {

template <typename E>
class EnumTable {
 public:
  EnumTable(std::initializer_list<NamedValue<E>> entries) : entries_(entries) {}
  // The words of an enum whose table lives in a lower library (e.g. actuator::FaultModeName):
  // the values are listed here, their words stay spelt in that one place.
  EnumTable(std::initializer_list<E> values, const char* (*name)(E)) {
    for (E value : values) entries_.push_back({value, name(value)});
  }

  std::optional<E> Find(std::string_view name) const { return ParseIn(entries_, name); }
  // "?" for a value outside the table (a cast from a bad integer).
  const char* Name(E value) const { return NameIn(entries_, value, "?"); }
  // "a, b, c": for error messages.
  std::string Names() const { return WordsOf(entries_); }

 private:
  std::vector<NamedValue<E>> entries_;
};

}  // namespace hgv::config
