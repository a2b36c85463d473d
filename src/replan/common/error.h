// Errors that carry where a problem was found: file, line, column, object.
#pragma once

#include <stdexcept>
#include <string>

namespace replan {

// Thrown for bad user input (scene, catalogue, task or program files). The message names the
// file and the element and says what was expected.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace replan
