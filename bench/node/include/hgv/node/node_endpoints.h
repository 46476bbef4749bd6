#pragma once
// The DDS endpoints a participant must see matched before it may start, each with the text that
// names what is missing ("no reader of measurement (controller)"), and every endpoint's QoS
// errors. Written once for the plant, controller and bridge nodes.

#include <functional>
#include <string>
#include <vector>

namespace hgv::dds {

class NodeEndpoints {
 public:
  // `endpoint` (a TopicReader or TopicWriter, which must outlive this) must be matched before the
  // start; missing_text names the partner that is not there.
  template <typename Endpoint>
  void Require(const Endpoint& endpoint, std::string missing_text) {
    entries_.push_back({[&endpoint] { return endpoint.matched() > 0; },
                        [&endpoint] { return endpoint.error(); }, std::move(missing_text)});
  }
  // `endpoint` need not be matched (a command topic used now and then); only its QoS is checked.
  template <typename Endpoint>
  void Watch(const Endpoint& endpoint) {
    entries_.push_back({nullptr, [&endpoint] { return endpoint.error(); }, ""});
  }

  bool Matched() const;
  // "<missing text>; " for every required endpoint not matched.
  std::string Missing() const;
  // "<error>; " for every endpoint with incompatible QoS.
  std::string QosErrors() const;

 private:
  struct Entry {
    std::function<bool()> matched;  // null: not required
    std::function<std::string()> error;
    std::string missing_text;
  };
  std::vector<Entry> entries_;
};

}  // namespace hgv::dds
