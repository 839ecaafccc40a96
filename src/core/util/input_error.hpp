// Bad user input (scenario file, --set, live edits): the message names the
// source (file:line or --set), the key, the value and the rule broken.
#pragma once

#include <stdexcept>
#include <string>

namespace mm {

class InputError : public std::runtime_error {
 public:
  InputError(std::string key, const std::string& message) : std::runtime_error(message), key_(std::move(key)) {}
  // Dotted key path, e.g. "controller.rho_switch" or "joints.2.min".
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

}  // namespace mm
