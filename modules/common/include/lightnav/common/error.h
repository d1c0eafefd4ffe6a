#pragma once
// lightnav::Error: the one exception type for bad user input (files, INI keys and values, flags).
// Its what() is a single plain line meant for the user, e.g.
//   "scenarios/x.ini: [room] size: expected 2 numbers, got 3"
// The CLI prints it as "lightnav: error: <what>" and exits with code 2.
#include <stdexcept>
#include <string>

namespace lightnav {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace lightnav
