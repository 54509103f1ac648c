// The one-line message a call refuses its input with: the tests' way to compare error words.
#pragma once

#include <string>

#include "armkin/error.hpp"

namespace armkin::test {

// what() of the InputError (ParamError included) that f throws; "" when it throws none.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace armkin::test
