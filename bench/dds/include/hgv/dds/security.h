#pragma once
// DDS-Security of a bench participant (bench.dds.security: on): the per-participant security
// profile, an XML participant profile whose properties (the builtin plugins PKI-DH,
// Access-Permissions, AES-GCM-GMAC and the participant's keys) are added to the participant's
// base profile. The property names and values live in that XML only (the template
// config/security/participant_security.xml, copied into the keys folder at set-up); this code
// fills in the template and loads the result.

#include <string>

namespace hgv::dds {

// A participant's security profile: `file` holds the participant profile `profile`. An empty
// file: no security (the participant runs on its base profile alone). Fast DDS keeps profiles
// per process by name: one process loads one file per participant name (every bench process is
// one participant; the launcher's is "launcher").
struct SecurityProfile {
  std::string file;
  std::string profile;
  bool enabled() const { return !file.empty(); }
};

// The template's name inside a keys folder (the set-up puts it there with the keys).
inline constexpr const char* kSecurityTemplateFile = "participant_security.xml";

// The profile name of participant `name` in its security file: hgv_security_<name>.
std::string SecurityProfileName(const std::string& name);

// Checks that keys_dir has what participant `name` needs: the template, the CA, its certificate and
// key, the signed governance and permissions. Throws DdsError naming the first file missing.
void CheckSecurityKeys(const std::string& keys_dir, const std::string& name);

// Writes participant `name`'s security profile to out_file from keys_dir's template: @NAME@ is
// `name` (its certificate and key are keys_dir/<name>.pem and .key), @KEYS@ is keys_dir. Checks
// that the CA, the participant's certificate and key, and the signed governance and permissions
// are there. Throws DdsError naming the file that is missing.
SecurityProfile WriteSecurityProfile(const std::string& keys_dir, const std::string& name,
                                     const std::string& out_file);

}  // namespace hgv::dds
