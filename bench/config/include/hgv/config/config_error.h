#pragma once
// The one error type of every config loader (scenario, bench section, CAN mapping, emulator).
// Its message always reads "file:line: key.path: what is wrong".

#include <stdexcept>

namespace hgv::config {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hgv::config
