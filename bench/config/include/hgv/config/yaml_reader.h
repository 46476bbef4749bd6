#pragma once
// Strict reading of one YAML mapping: every key read is remembered, so that Finish() can reject the
// keys nobody asked for (a misspelt key must not silently fall back to a default). Every error names
// the file, the line and the full key path.

#include <cstdint>
#include <set>
#include <string>

#include <yaml-cpp/yaml.h>

namespace hgv::bench {

class YamlMap {
 public:
  // `path` is the dotted key path of this mapping ("" for the document root).
  YamlMap(const YAML::Node& node, std::string path, std::string file);

  bool Has(const std::string& key) const;
  double Number(const std::string& key);
  double PositiveNumber(const std::string& key);
  std::uint64_t Unsigned(const std::string& key);
  bool Bool(const std::string& key);
  std::string String(const std::string& key);
  YamlMap Map(const std::string& key);
  // A sequence (or any node) under key; the caller reads it with the helpers below.
  YAML::Node Node(const std::string& key);
  // Marks a key as known without reading it (sections parsed by someone else).
  void Accept(const std::string& key);

  // Throws ConfigError for every key present that was not read or accepted.
  void Finish() const;

  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;
  std::string KeyPath(const std::string& key) const;
  const std::string& file() const { return file_; }

 private:
  const YAML::Node& Required(const std::string& key);

  YAML::Node node_;
  std::string path_;
  std::string file_;
  std::set<std::string> read_;
  YAML::Node last_;
};

// Number out of an arbitrary node, with the same error style (used for list elements).
double NodeNumber(const YAML::Node& node, const std::string& key_path, const std::string& file);

}  // namespace hgv::bench
