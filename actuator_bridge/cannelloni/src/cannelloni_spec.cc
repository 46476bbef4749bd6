#include "hgv/can/cannelloni_spec.h"

#include <arpa/inet.h>

#include <cstdlib>
#include <stdexcept>

namespace hgv::can {
namespace {

[[noreturn]] void Bad(const std::string& spec, const std::string& why) {
  throw std::invalid_argument(
      "cannelloni spec '" + spec + "': " + why +
      " (expected local=IP:PORT,remote=IP:PORT[,batch=N][,any_source=0|1])");
}

unsigned long Number(const std::string& spec, const std::string& key, const std::string& text,
                     unsigned long max) {
  char* end = nullptr;
  const unsigned long v = std::strtoul(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || text[0] == '-' || v > max) {
    Bad(spec, key + " '" + text + "' is not a number in 0.." + std::to_string(max));
  }
  return v;
}

void Endpoint(const std::string& spec, const std::string& key, const std::string& value,
              std::string* address, uint16_t* port) {
  const size_t colon = value.rfind(':');
  if (colon == std::string::npos) Bad(spec, key + " '" + value + "' has no :PORT");
  *address = value.substr(0, colon);
  in_addr probe{};
  if (inet_pton(AF_INET, address->c_str(), &probe) != 1) {
    Bad(spec, key + " address '" + *address + "' is not numeric IPv4");
  }
  *port = static_cast<uint16_t>(Number(spec, key + " port", value.substr(colon + 1), 65535));
}

}  // namespace

CannelloniOptions ParseCannelloniSpec(const std::string& spec) {
  CannelloniOptions o;
  bool have_local = false;
  bool have_remote = false;
  size_t start = 0;
  while (start <= spec.size()) {
    const size_t comma = spec.find(',', start);
    const std::string item =
        spec.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    start = comma == std::string::npos ? spec.size() + 1 : comma + 1;
    const size_t eq = item.find('=');
    if (eq == std::string::npos) Bad(spec, "'" + item + "' is not key=value");
    const std::string key = item.substr(0, eq);
    const std::string value = item.substr(eq + 1);
    if (key == "local") {
      Endpoint(spec, key, value, &o.local_address, &o.local_port);
      have_local = true;
    } else if (key == "remote") {
      Endpoint(spec, key, value, &o.remote_address, &o.remote_port);
      if (o.remote_port == 0) Bad(spec, "remote port must not be 0");
      have_remote = true;
    } else if (key == "batch") {
      o.max_frames_per_datagram = Number(spec, key, value, 1000);
      if (o.max_frames_per_datagram == 0) Bad(spec, "batch must be >= 1");
    } else if (key == "any_source") {
      o.accept_any_source = Number(spec, key, value, 1) == 1;
    } else {
      Bad(spec, "unknown key '" + key + "'");
    }
  }
  if (!have_local) Bad(spec, "local=IP:PORT missing");
  if (!have_remote) Bad(spec, "remote=IP:PORT missing");
  return o;
}

std::string FormatCannelloniSpec(const CannelloniOptions& o) {
  std::string s = "local=" + o.local_address + ":" + std::to_string(o.local_port) +
                  ",remote=" + o.remote_address + ":" + std::to_string(o.remote_port);
  if (o.max_frames_per_datagram != 1) s += ",batch=" + std::to_string(o.max_frames_per_datagram);
  if (o.accept_any_source) s += ",any_source=1";
  return s;
}

}  // namespace hgv::can
