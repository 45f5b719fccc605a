#pragma once
// Bad input from a user (config file, table, command-line value). The program prints the
// message on one line and exits with code 2. The message names where (file, key, line)
// and what is allowed, e.g. "rotor.toml:12: bearing.clearance = -1e-06: must be > 0 [m]".
#include <stdexcept>
#include <string>

namespace rotorsim {

struct InputError : std::runtime_error {
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace rotorsim
