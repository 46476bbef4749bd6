#include "hgv/node/node_endpoints.h"

namespace hgv::dds {

bool NodeEndpoints::Matched() const {
  for (const Entry& e : entries_) {
    if (e.matched && !e.matched()) return false;
  }
  return true;
}

std::string NodeEndpoints::Missing() const {
  std::string s;
  for (const Entry& e : entries_) {
    if (e.matched && !e.matched()) s += e.missing_text + "; ";
  }
  return s;
}

std::string NodeEndpoints::QosErrors() const {
  std::string s;
  for (const Entry& e : entries_) {
    const std::string error = e.error();
    if (!error.empty()) s += error + "; ";
  }
  return s;
}

}  // namespace hgv::dds
