#pragma once
// Reading YAML config with errors that name the file and the key path
// ("servos.rudder.feedback.id"). Unknown keys are errors too, so that a misspelt key is not
// silently ignored.

#include <yaml-cpp/yaml.h>

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace hgv::can {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class YamlReader {
 public:
  YamlReader(YAML::Node node, std::string source, std::string path = "");
  static YamlReader LoadFile(const std::string& file);

  bool Has(const std::string& key) const;
  YamlReader Child(const std::string& key) const;                  // required map child
  std::vector<YamlReader> Sequence(const std::string& key) const;  // required sequence
  std::vector<std::string> Keys() const;

  double Double(const std::string& key) const;
  double Double(const std::string& key, double fallback) const;
  double PositiveDouble(const std::string& key, double fallback) const;
  int64_t Integer(const std::string& key) const;  // decimal or 0x hex
  int64_t Integer(const std::string& key, int64_t fallback) const;
  bool Bool(const std::string& key, bool fallback) const;
  std::string String(const std::string& key) const;
  std::string String(const std::string& key, const std::string& fallback) const;
  // One of `choices`; the error lists them.
  std::string Choice(const std::string& key, const std::vector<std::string>& choices,
                     const std::string& fallback) const;
  std::vector<double> Doubles(const std::string& key, size_t count) const;
  std::vector<int64_t> Integers(const std::string& key, size_t count) const;

  // Throws if the map has keys outside `allowed`.
  void CheckKeys(const std::set<std::string>& allowed) const;
  [[noreturn]] void Fail(const std::string& key, const std::string& what) const;
  std::string KeyPath(const std::string& key) const;
  const YAML::Node& node() const { return node_; }
  const std::string& source() const { return source_; }

 private:
  YAML::Node Get(const std::string& key) const;
  int64_t ParseInteger(const YAML::Node& n, const std::string& key) const;
  double ParseDouble(const YAML::Node& n, const std::string& key) const;
  YAML::Node node_;
  std::string source_;
  std::string path_;
};

}  // namespace hgv::can
