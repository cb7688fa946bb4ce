// hexcp — mesh core: the error type of bad input.
#pragma once

#include <stdexcept>
#include <string>

namespace hexcp {

/// Bad input: a message of the form "file:line: what" (or "file: what" when
/// no line applies). Thrown by readers and by validation of a boundary.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& msg) : std::runtime_error(msg) {}
};

/// "file:line: " or "file: " when line is 0, or "" when file is empty.
std::string where(const std::string& file, int line);

}  // namespace hexcp
