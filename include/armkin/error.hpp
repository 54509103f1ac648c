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

// Every number a message shows: %g, with more digits where the shortest text that reads back as
// the same double needs them (to_chars: 1.6900001, not %g's 1.69), never to_string's 0.000000.
std::string number_text(double v);

}  // namespace armkin
