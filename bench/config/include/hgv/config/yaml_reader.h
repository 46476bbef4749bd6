#pragma once
// The one strict YAML reader of every config loader. A reader views one node (usually a mapping)
// at a key path ("servos.rudder.feedback"); every key read (or asked for with Has) is
// remembered, so that Finish() rejects the keys nobody asked for: a misspelt key must not fall
// back to a default silently. A mapping with the same key twice is rejected when it is viewed
// (yaml-cpp keeps both and answers with the first, so a bad duplicate could hide behind a good
// one). Numbers must be finite. Every error is a ConfigError "file:line: key.path: what".
//
// A file may start with `extends: BASE.yaml` (relative to its own folder) and state only what
// differs: a key absent from the file is looked up in its base (which may extend another);
// mappings merge key by key, lists and scalars replace. Keys of every layer are checked by
// Finish(), so a key the base does not allow is as unknown in the extending file, and each error
// names the file (and line) the offending value is written in.

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "hgv/config/config_error.h"
#include "hgv/config/enum_table.h"

namespace hgv::config {

class YamlReader {
 public:
  // `path` is the key path of `node` ("" for the document root). No `extends:` here.
  YamlReader(YAML::Node node, std::string file, std::string path = "");
  // A document, following its `extends:` (relative to the folder of `file` / `source`).
  static YamlReader LoadFile(const std::string& file);
  static YamlReader Parse(const std::string& text, const std::string& source);

  // Present and not null. Marks the key as known.
  bool Has(const std::string& key);

  // Required values (missing: error) ...
  double Number(const std::string& key);
  double PositiveNumber(const std::string& key);
  std::int64_t Integer(const std::string& key);  // decimal or 0x hex
  std::uint64_t Unsigned(const std::string& key);
  bool Bool(const std::string& key);
  std::string String(const std::string& key);
  template <typename E>
  E Enum(const std::string& key, const EnumTable<E>& table) {
    return Child(key).AsEnum(table);
  }
  // ... and optional ones with their default.
  double Number(const std::string& key, double fallback);
  double PositiveNumber(const std::string& key, double fallback);
  double NumberIn(const std::string& key, double fallback, double min, double max);
  // Required, in [min, max]; `what` says what the bound protects ("a vehicle's mass, kg"), so the
  // message reads "must be in [1, 1e+07] (a vehicle's mass, kg), got 1e-300".
  double BoundedNumber(const std::string& key, double min, double max, const std::string& what);
  std::int64_t Integer(const std::string& key, std::int64_t fallback);
  std::int64_t IntegerIn(const std::string& key, std::int64_t fallback, std::int64_t min,
                         std::int64_t max);
  bool Bool(const std::string& key, bool fallback);
  std::string String(const std::string& key, const std::string& fallback);
  template <typename E>
  E Enum(const std::string& key, const EnumTable<E>& table, E fallback) {
    return Has(key) ? Enum(key, table) : fallback;
  }

  // The value under key, viewed by its own reader (required).
  YamlReader Child(const std::string& key);
  YamlReader Map(const std::string& key);  // must be a mapping
  // A mapping that may be absent or null (then an empty one: every key takes its default).
  YamlReader OptionalMap(const std::string& key);
  // A list under key; count 0: any length, else exactly count elements.
  std::vector<YamlReader> List(const std::string& key, std::size_t count = 0);
  std::vector<double> Numbers(const std::string& key, std::size_t count);
  std::vector<std::int64_t> Integers(const std::string& key, std::size_t count);

  // This node itself as a value (list elements).
  double AsNumber() const;
  std::int64_t AsInteger() const;
  std::string AsString() const;
  std::vector<YamlReader> AsList(std::size_t count = 0) const;
  template <typename E>
  E AsEnum(const EnumTable<E>& table) const {
    const std::string text = AsString();
    const auto value = table.Find(text);
    if (!value) FailHere("must be one of: " + table.Names() + " (got '" + text + "')");
    return *value;
  }

  // Throws for every key present that nobody read or asked for.
  void Finish() const;

  // The value as this reader sees it, as one node: the layers merged as Child merges them
  // (mappings key by key, the first layer's list or scalar wins), without the root's `extends`.
  // Scalars keep their original text, so the merged document reads back to the same values.
  YAML::Node Merged() const;

  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;
  [[noreturn]] void FailHere(const std::string& message) const;
  std::string KeyPath(const std::string& key) const;
  bool IsMap() const { return layers_.front().node.IsMap(); }
  // The file of the value viewed (of the extending file where it sets the value).
  const std::string& file() const { return layers_.front().file; }
  const std::string& path() const { return path_; }

 private:
  // One file's node at path_. layers_[0] is the extending file, then what it extends.
  struct Layer {
    YAML::Node node;
    std::string file;
  };
  YamlReader(std::vector<Layer> layers, std::string path);
  static YamlReader WithBase(YAML::Node root, const std::string& file, int depth);
  static YamlReader LoadFile(const std::string& file, int depth);
  // The first layer that has key (nullptr if none) and its value there.
  const Layer* Find(const std::string& key, YAML::Node* value) const;
  [[noreturn]] void FailAt(const Layer& layer, const YAML::Node& at, const std::string& key_path,
                           const std::string& message) const;
  const YAML::Node& top() const { return layers_.front().node; }
  std::string UnreadKeys() const;

  std::vector<Layer> layers_;
  std::string path_;
  std::set<std::string> known_;
};

}  // namespace hgv::config
