#include "hgv/config/yaml_reader.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "document_text.h"

namespace hgv::config {

namespace {

constexpr int kMaxExtendsDepth = 8;  // a deeper chain is a cycle

std::string Location(const std::string& file, const YAML::Node& node) {
  if (node.IsDefined() && node.Mark().line >= 0) {
    return file + ":" + std::to_string(node.Mark().line + 1);
  }
  return file;
}

std::string Describe(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

std::string Shortest(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

ConfigError SyntaxError(const std::string& file, const YAML::ParserException& e) {
  return ConfigError(file + ":" + std::to_string(e.mark.line + 1) +
                     ": YAML syntax error: " + e.msg);
}

// Lookup by iteration: operator[] on a mutable node would insert the key into the document.
YAML::Node Lookup(const YAML::Node& map, const std::string& key) {
  if (map.IsMap()) {
    for (const auto& entry : map) {
      if (entry.first.Scalar() == key) return entry.second;
    }
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

void RejectDuplicateKeys(const YAML::Node& map, const std::string& file, const std::string& path) {
  if (!map.IsMap()) return;
  std::map<std::string, YAML::Node> seen;
  for (const auto& entry : map) {
    const std::string key = entry.first.Scalar();
    const auto [first, inserted] = seen.emplace(key, entry.first);
    if (!inserted) {
      throw ConfigError(Location(file, entry.first) + ": " +
                        (path.empty() ? key : path + "." + key) + ": duplicate key (first at line " +
                        std::to_string(first->second.Mark().line + 1) +
                        "; YAML would silently keep only one)");
    }
  }
}

// The merge of Child over nodes (first: the extending file): the first node that is not a mapping
// replaces everything below it; mappings merge key by key.
YAML::Node MergeLayers(const std::vector<YAML::Node>& nodes) {
  if (!nodes.front().IsMap()) return YAML::Clone(nodes.front());
  std::vector<YAML::Node> maps;
  for (const YAML::Node& n : nodes) {
    if (!n.IsMap()) break;
    maps.push_back(n);
  }
  YAML::Node merged(YAML::NodeType::Map);
  std::set<std::string> done;
  for (const YAML::Node& map : maps) {
    for (const auto& entry : map) {
      const std::string key = entry.first.Scalar();
      if (!done.insert(key).second) continue;
      std::vector<YAML::Node> values;
      for (const YAML::Node& m : maps) {
        const YAML::Node value = Lookup(m, key);
        if (value.IsDefined()) values.push_back(value);
      }
      merged[key] = MergeLayers(values);
    }
  }
  return merged;
}

}  // namespace

YAML::Node YamlReader::Merged() const {
  std::vector<YAML::Node> nodes;
  for (const Layer& layer : layers_) nodes.push_back(layer.node);
  YAML::Node merged = MergeLayers(nodes);
  if (path_.empty() && merged.IsMap()) merged.remove("extends");
  return merged;
}

YamlReader::YamlReader(YAML::Node node, std::string file, std::string path)
    : YamlReader(std::vector<Layer>{{std::move(node), std::move(file)}}, std::move(path)) {}

YamlReader::YamlReader(std::vector<Layer> layers, std::string path)
    : layers_(std::move(layers)), path_(std::move(path)) {
  for (const Layer& layer : layers_) RejectDuplicateKeys(layer.node, layer.file, path_);
}

YamlReader YamlReader::WithBase(YAML::Node root, const std::string& file, int depth) {
  YamlReader reader(root, file);
  if (!reader.Has("extends")) return reader;
  const std::string base = reader.String("extends");
  namespace fs = std::filesystem;
  const fs::path base_path =
      fs::path(base).is_absolute() ? fs::path(base) : fs::absolute(file).parent_path() / base;
  if (depth >= kMaxExtendsDepth) reader.Fail("extends", "too deep (a cycle?)");
  try {
    YamlReader parent = LoadFile(base_path.lexically_normal().string(), depth + 1);
    for (Layer& layer : parent.layers_) reader.layers_.push_back(std::move(layer));
  } catch (const ConfigError& e) {
    reader.Fail("extends", e.what());
  }
  return reader;
}

YamlReader YamlReader::LoadFile(const std::string& file, int depth) {
  const std::string text = ReadDocument(file);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw SyntaxError(file, e);
  }
  return WithBase(root, file, depth);
}

YamlReader YamlReader::LoadFile(const std::string& file) {
  return LoadFile(file, 0);
}

YamlReader YamlReader::Parse(const std::string& text, const std::string& source) {
  CheckDocumentText(text, source);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw SyntaxError(source, e);
  }
  return WithBase(root, source, 0);
}

std::string YamlReader::KeyPath(const std::string& key) const {
  if (path_.empty()) return key;
  if (key.empty()) return path_;
  return key[0] == '[' ? path_ + key : path_ + "." + key;
}

const YamlReader::Layer* YamlReader::Find(const std::string& key, YAML::Node* value) const {
  for (const Layer& layer : layers_) {
    const YAML::Node found = Lookup(layer.node, key);
    if (found.IsDefined()) {
      *value = found;
      return &layer;
    }
  }
  return nullptr;
}

void YamlReader::FailAt(const Layer& layer, const YAML::Node& at, const std::string& key_path,
                        const std::string& message) const {
  throw ConfigError(Location(layer.file, at) + ": " + (key_path.empty() ? "document" : key_path) +
                    ": " + message);
}

void YamlReader::Fail(const std::string& key, const std::string& message) const {
  YAML::Node value;
  const Layer* layer = Find(key, &value);
  if (layer) FailAt(*layer, value, KeyPath(key), message);
  FailAt(layers_.front(), top(), KeyPath(key), message);
}

void YamlReader::FailHere(const std::string& message) const {
  FailAt(layers_.front(), top(), path_, message);
}

bool YamlReader::Has(const std::string& key) {
  known_.insert(key);
  YAML::Node value;
  return Find(key, &value) && !value.IsNull();
}

// Mappings merge down the layers (the first one that sets the key, and the bases below it as long
// as they hold a mapping there too); a list or a scalar replaces whatever the bases hold.
YamlReader YamlReader::Child(const std::string& key) {
  if (!IsMap()) FailHere("must be a mapping, got " + Describe(top()));
  if (!Has(key)) Fail(key, "missing required key" + UnreadKeys());
  std::vector<Layer> merged;
  for (const Layer& layer : layers_) {
    const YAML::Node value = Lookup(layer.node, key);
    if (!value.IsDefined()) continue;
    if (!merged.empty() && !value.IsMap()) break;
    merged.push_back({value, layer.file});
    if (!value.IsMap()) break;
  }
  return YamlReader(std::move(merged), KeyPath(key));
}

YamlReader YamlReader::Map(const std::string& key) {
  YamlReader child = Child(key);
  if (!child.IsMap()) child.FailHere("must be a mapping, got " + Describe(child.top()));
  return child;
}

YamlReader YamlReader::OptionalMap(const std::string& key) {
  if (!Has(key)) return YamlReader(YAML::Node(YAML::NodeType::Map), file(), KeyPath(key));
  return Map(key);
}

std::vector<YamlReader> YamlReader::List(const std::string& key, std::size_t count) {
  return Child(key).AsList(count);
}

std::vector<YamlReader> YamlReader::AsList(std::size_t count) const {
  if (!top().IsSequence()) FailHere("expected a list, got " + Describe(top()));
  if (count != 0 && top().size() != count) {
    FailHere("expected a list of " + std::to_string(count) + " elements, got " +
             std::to_string(top().size()));
  }
  std::vector<YamlReader> items;
  for (std::size_t i = 0; i < top().size(); ++i) {
    items.push_back(YamlReader(top()[i], file(), KeyPath("[" + std::to_string(i) + "]")));
  }
  return items;
}

double YamlReader::AsNumber() const {
  double value = 0.0;
  if (!top().IsScalar() || !YAML::convert<double>::decode(top(), value)) {
    FailHere("expected a number, got " + Describe(top()));
  }
  if (!std::isfinite(value)) FailHere("must be finite, got " + Describe(top()));
  return value;
}

std::int64_t YamlReader::AsInteger() const {
  const std::string text = top().IsScalar() ? top().Scalar() : "";
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text.c_str(), &end, 0);
  if (text.empty() || *end != '\0' || errno != 0) {
    FailHere("expected an integer (decimal or 0x hex), got " + Describe(top()));
  }
  return value;
}

std::string YamlReader::AsString() const {
  if (!top().IsScalar()) FailHere("expected a string, got " + Describe(top()));
  return top().Scalar();
}

double YamlReader::Number(const std::string& key) {
  return Child(key).AsNumber();
}

double YamlReader::PositiveNumber(const std::string& key) {
  const double value = Number(key);
  if (!(value > 0.0)) Fail(key, "must be > 0, got " + Shortest(value));
  return value;
}

std::int64_t YamlReader::Integer(const std::string& key) {
  return Child(key).AsInteger();
}

std::uint64_t YamlReader::Unsigned(const std::string& key) {
  const YamlReader child = Child(key);
  std::uint64_t value = 0;
  const std::string text = child.top().IsScalar() ? child.top().Scalar() : "";
  if (text.empty() || text[0] == '-' || !YAML::convert<std::uint64_t>::decode(child.top(), value)) {
    child.FailHere("expected a non-negative integer, got " + Describe(child.top()));
  }
  return value;
}

bool YamlReader::Bool(const std::string& key) {
  const YamlReader child = Child(key);
  bool value = false;
  if (!child.top().IsScalar() || !YAML::convert<bool>::decode(child.top(), value)) {
    child.FailHere("expected true or false, got " + Describe(child.top()));
  }
  return value;
}

std::string YamlReader::String(const std::string& key) {
  return Child(key).AsString();
}

double YamlReader::Number(const std::string& key, double fallback) {
  return Has(key) ? Number(key) : fallback;
}

double YamlReader::PositiveNumber(const std::string& key, double fallback) {
  return Has(key) ? PositiveNumber(key) : fallback;
}

double YamlReader::NumberIn(const std::string& key, double fallback, double min, double max) {
  const double value = Number(key, fallback);
  if (value < min || value > max) {
    Fail(key, "must be in [" + Shortest(min) + ", " + Shortest(max) + "], got " + Shortest(value));
  }
  return value;
}

double YamlReader::BoundedNumber(const std::string& key, double min, double max,
                                 const std::string& what) {
  const double value = Number(key);
  if (value < min || value > max) {
    Fail(key, "must be in [" + Shortest(min) + ", " + Shortest(max) + "] (" + what + "), got " +
                  Shortest(value));
  }
  return value;
}

std::int64_t YamlReader::Integer(const std::string& key, std::int64_t fallback) {
  return Has(key) ? Integer(key) : fallback;
}

std::int64_t YamlReader::IntegerIn(const std::string& key, std::int64_t fallback, std::int64_t min,
                                   std::int64_t max) {
  const std::int64_t value = Integer(key, fallback);
  if (value < min || value > max) {
    Fail(key, "must be an integer in " + std::to_string(min) + ".." + std::to_string(max) +
                  ", got " + std::to_string(value));
  }
  return value;
}

bool YamlReader::Bool(const std::string& key, bool fallback) {
  return Has(key) ? Bool(key) : fallback;
}

std::string YamlReader::String(const std::string& key, const std::string& fallback) {
  return Has(key) ? String(key) : fallback;
}

std::vector<double> YamlReader::Numbers(const std::string& key, std::size_t count) {
  std::vector<double> values;
  for (const YamlReader& item : List(key, count)) values.push_back(item.AsNumber());
  return values;
}

std::vector<std::int64_t> YamlReader::Integers(const std::string& key, std::size_t count) {
  std::vector<std::int64_t> values;
  for (const YamlReader& item : List(key, count)) values.push_back(item.AsInteger());
  return values;
}

// The keys of this mapping nobody asked for yet: a missing key is often one of them misspelt.
std::string YamlReader::UnreadKeys() const {
  std::string unread;
  for (const Layer& layer : layers_) {
    if (!layer.node.IsMap()) continue;
    for (const auto& entry : layer.node) {
      if (known_.count(entry.first.Scalar()) == 0) {
        unread += (unread.empty() ? "" : ", ") + entry.first.Scalar();
      }
    }
  }
  return unread.empty() ? "" : " (misspelt? not read yet here: " + unread + ")";
}

void YamlReader::Finish() const {
  for (const Layer& layer : layers_) {
    if (!layer.node.IsMap()) continue;
    for (const auto& entry : layer.node) {
      const std::string key = entry.first.Scalar();
      if (known_.count(key) != 0) continue;
      std::string allowed;
      for (const std::string& k : known_) allowed += (allowed.empty() ? "" : ", ") + k;
      FailAt(layer, entry.first, KeyPath(key), "unknown key (expected one of: " + allowed + ")");
    }
  }
}

}  // namespace hgv::config
