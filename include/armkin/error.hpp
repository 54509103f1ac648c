// The one exception armkin throws: the input (a model, a name, a number, a flag) is wrong.
// Its message is a single line that names the problem and, where there are some, the valid
// choices. The command-line tool prints it and exits with code 2.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace armkin {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "a, b, c" (or "(none)"), for error messages that list the alternatives.
std::string join_names(const std::vector<std::string>& names);

// A number as a message shows it: the shortest of printf's %g (0, -0.01, 1e-05), not
// std::to_string's six fixed decimals (0.000000).
std::string number_text(double v);

}  // namespace armkin
