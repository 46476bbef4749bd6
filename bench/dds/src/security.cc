#include "hgv/dds/security.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "hgv/dds/participant.h"

namespace hgv::dds {

namespace {

namespace fs = std::filesystem;

void Require(const fs::path& file, const std::string& what) {
  if (!fs::is_regular_file(file)) {
    throw DdsError("DDS-Security: " + what + " " + file.string() +
                   " not found (the build makes the keys: target hgv_security_keys)");
  }
}

void ReplaceAll(std::string& text, const std::string& from, const std::string& to) {
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
}

}  // namespace

std::string SecurityProfileName(const std::string& name) {
  return "hgv_security_" + name;
}

void CheckSecurityKeys(const std::string& keys_dir, const std::string& name) {
  const fs::path keys = fs::absolute(keys_dir).lexically_normal();
  Require(keys / kSecurityTemplateFile, "profile template");
  Require(keys / "ca.pem", "CA certificate");
  Require(keys / (name + ".pem"), "certificate of '" + name + "'");
  Require(keys / (name + ".key"), "private key of '" + name + "'");
  Require(keys / "governance.p7s", "signed governance");
  Require(keys / "permissions.p7s", "signed permissions");
}

SecurityProfile WriteSecurityProfile(const std::string& keys_dir, const std::string& name,
                                     const std::string& out_file) {
  CheckSecurityKeys(keys_dir, name);
  const fs::path keys = fs::absolute(keys_dir).lexically_normal();
  std::ifstream in(keys / kSecurityTemplateFile);
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  ReplaceAll(xml, "@NAME@", name);
  ReplaceAll(xml, "@KEYS@", keys.string());
  fs::create_directories(fs::path(out_file).parent_path());
  std::ofstream out(out_file);
  out << xml;
  if (!out) throw DdsError("cannot write the security profile " + out_file);
  return {out_file, SecurityProfileName(name)};
}

}  // namespace hgv::dds
