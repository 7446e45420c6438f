#pragma once
// scx::Error: the one exception type at the boundary (files, configs, CLI). Its message is one line
// that names the problem and its context; the CLI prints it and exits 2.
#include <stdexcept>
#include <string>

namespace scx {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace scx
