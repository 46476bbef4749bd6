#include "hgv/can/yaml_reader.h"

#include <cmath>
#include <cstdlib>

namespace hgv::can {

YamlReader::YamlReader(YAML::Node node, std::string source, std::string path)
    : node_(std::move(node)), source_(std::move(source)), path_(std::move(path)) {}

YamlReader YamlReader::LoadFile(const std::string& file) {
  try {
    return YamlReader(YAML::LoadFile(file), file);
  } catch (const YAML::BadFile&) {
    throw ConfigError(file + ": cannot open the file");
  } catch (const YAML::ParserException& e) {
    throw ConfigError(file + ": not valid YAML: " + e.what());
  }
}

std::string YamlReader::KeyPath(const std::string& key) const {
  if (path_.empty()) return key;
  if (key.empty()) return path_;
  return key[0] == '[' ? path_ + key : path_ + "." + key;
}

void YamlReader::Fail(const std::string& key, const std::string& what) const {
  throw ConfigError(source_ + ": " + KeyPath(key) + ": " + what);
}

bool YamlReader::Has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

YAML::Node YamlReader::Get(const std::string& key) const {
  if (!node_.IsMap()) Fail("", "expected a map of keys");
  YAML::Node n = node_[key];
  if (!n.IsDefined() || n.IsNull()) Fail(key, "missing (required)");
  return n;
}

YamlReader YamlReader::Child(const std::string& key) const {
  YAML::Node n = Get(key);
  if (!n.IsMap()) Fail(key, "expected a map of keys");
  return YamlReader(n, source_, KeyPath(key));
}

std::vector<YamlReader> YamlReader::Sequence(const std::string& key) const {
  YAML::Node n = Get(key);
  if (!n.IsSequence()) Fail(key, "expected a list");
  std::vector<YamlReader> out;
  for (size_t i = 0; i < n.size(); ++i) {
    out.emplace_back(n[i], source_, KeyPath(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

std::vector<std::string> YamlReader::Keys() const {
  std::vector<std::string> keys;
  if (!node_.IsMap()) return keys;
  for (const auto& kv : node_) keys.push_back(kv.first.as<std::string>());
  return keys;
}

void YamlReader::CheckKeys(const std::set<std::string>& allowed) const {
  if (!node_.IsMap()) Fail("", "expected a map of keys");
  for (const std::string& k : Keys()) {
    if (allowed.count(k) == 0) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      Fail(k, "unknown key (expected one of: " + list + ")");
    }
  }
}

int64_t YamlReader::ParseInteger(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) Fail(key, "expected an integer");
  const std::string text = n.Scalar();
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 0);
  if (text.empty() || *end != '\0' || errno != 0) {
    Fail(key, "expected an integer (decimal or 0x hex), got '" + text + "'");
  }
  return v;
}

double YamlReader::ParseDouble(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) Fail(key, "expected a number");
  const std::string text = n.Scalar();
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) {
    Fail(key, "expected a finite number, got '" + text + "'");
  }
  return v;
}

double YamlReader::Double(const std::string& key) const {
  return ParseDouble(Get(key), key);
}
double YamlReader::Double(const std::string& key, double fallback) const {
  return Has(key) ? Double(key) : fallback;
}
double YamlReader::PositiveDouble(const std::string& key, double fallback) const {
  const double v = Double(key, fallback);
  if (!(v > 0.0)) Fail(key, "must be > 0, got " + std::to_string(v));
  return v;
}
int64_t YamlReader::Integer(const std::string& key) const {
  return ParseInteger(Get(key), key);
}
int64_t YamlReader::Integer(const std::string& key, int64_t fallback) const {
  return Has(key) ? Integer(key) : fallback;
}

bool YamlReader::Bool(const std::string& key, bool fallback) const {
  if (!Has(key)) return fallback;
  const std::string s = Get(key).Scalar();
  if (s == "true") return true;
  if (s == "false") return false;
  Fail(key, "expected true or false, got '" + s + "'");
}

std::string YamlReader::String(const std::string& key) const {
  YAML::Node n = Get(key);
  if (!n.IsScalar()) Fail(key, "expected a string");
  return n.Scalar();
}
std::string YamlReader::String(const std::string& key, const std::string& fallback) const {
  return Has(key) ? String(key) : fallback;
}

std::string YamlReader::Choice(const std::string& key, const std::vector<std::string>& choices,
                               const std::string& fallback) const {
  const std::string v = String(key, fallback);
  std::string list;
  for (const std::string& c : choices) {
    if (c == v) return v;
    list += (list.empty() ? "" : ", ") + c;
  }
  Fail(key, "'" + v + "' is not one of: " + list);
}

std::vector<double> YamlReader::Doubles(const std::string& key, size_t count) const {
  YAML::Node n = Get(key);
  if (!n.IsSequence() || n.size() != count) {
    Fail(key, "expected a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> out;
  for (size_t i = 0; i < count; ++i)
    out.push_back(ParseDouble(n[i], key + "[" + std::to_string(i) + "]"));
  return out;
}

std::vector<int64_t> YamlReader::Integers(const std::string& key, size_t count) const {
  YAML::Node n = Get(key);
  if (!n.IsSequence() || n.size() != count) {
    Fail(key, "expected a list of " + std::to_string(count) + " integers");
  }
  std::vector<int64_t> out;
  for (size_t i = 0; i < count; ++i)
    out.push_back(ParseInteger(n[i], key + "[" + std::to_string(i) + "]"));
  return out;
}

}  // namespace hgv::can
