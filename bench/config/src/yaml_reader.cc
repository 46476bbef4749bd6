#include "hgv/config/yaml_reader.h"

#include <cmath>
#include <sstream>

#include "hgv/config/scenario_config.h"

namespace hgv::bench {

namespace {

std::string Location(const std::string& file, const YAML::Node& node) {
  std::ostringstream s;
  s << file;
  if (node.IsDefined() && node.Mark().line >= 0) s << ":" << node.Mark().line + 1;
  return s.str();
}

std::string Describe(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

}  // namespace

YamlMap::YamlMap(const YAML::Node& node, std::string path, std::string file)
    : node_(node), path_(std::move(path)), file_(std::move(file)) {
  if (!node_.IsMap()) {
    throw ConfigError(Location(file_, node_) + ": " + (path_.empty() ? "document" : path_) +
                      ": expected a mapping, got " + Describe(node_));
  }
}

std::string YamlMap::KeyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void YamlMap::Fail(const std::string& key, const std::string& message) const {
  const YAML::Node child = node_[key];
  throw ConfigError(Location(file_, child.IsDefined() ? child : node_) + ": " + KeyPath(key) +
                    ": " + message);
}

bool YamlMap::Has(const std::string& key) const { return node_[key].IsDefined(); }

const YAML::Node& YamlMap::Required(const std::string& key) {
  read_.insert(key);
  last_ = node_[key];
  if (!last_.IsDefined() || last_.IsNull()) Fail(key, "missing required key");
  return last_;
}

double NodeNumber(const YAML::Node& node, const std::string& key_path, const std::string& file) {
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value)) {
    throw ConfigError(Location(file, node) + ": " + key_path + ": expected a number, got " +
                      Describe(node));
  }
  if (!std::isfinite(value)) {
    throw ConfigError(Location(file, node) + ": " + key_path + ": must be finite");
  }
  return value;
}

double YamlMap::Number(const std::string& key) { return NodeNumber(Required(key), KeyPath(key), file_); }

double YamlMap::PositiveNumber(const std::string& key) {
  const double value = Number(key);
  if (!(value > 0.0)) Fail(key, "must be > 0, got " + node_[key].Scalar());
  return value;
}

std::uint64_t YamlMap::Unsigned(const std::string& key) {
  const YAML::Node& node = Required(key);
  std::uint64_t value = 0;
  const std::string text = node.IsScalar() ? node.Scalar() : "";
  if (!node.IsScalar() || text.empty() || text[0] == '-' ||
      !YAML::convert<std::uint64_t>::decode(node, value)) {
    Fail(key, "expected a non-negative integer, got " + Describe(node));
  }
  return value;
}

bool YamlMap::Bool(const std::string& key) {
  const YAML::Node& node = Required(key);
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
    Fail(key, "expected true or false, got " + Describe(node));
  }
  return value;
}

std::string YamlMap::String(const std::string& key) {
  const YAML::Node& node = Required(key);
  if (!node.IsScalar()) Fail(key, "expected a string, got " + Describe(node));
  return node.Scalar();
}

YamlMap YamlMap::Map(const std::string& key) { return YamlMap(Required(key), KeyPath(key), file_); }

YAML::Node YamlMap::Node(const std::string& key) { return Required(key); }

void YamlMap::Accept(const std::string& key) { read_.insert(key); }

void YamlMap::Finish() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>();
    if (read_.count(key) == 0) {
      throw ConfigError(Location(file_, entry.first) + ": " + KeyPath(key) + ": unknown key");
    }
  }
}

}  // namespace hgv::bench
