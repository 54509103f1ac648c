// One way to print an experiment's result: the JSON object with --json, else the table.
#pragma once

#include "cli.hpp"

namespace armkin::cli {

// to_json and print_table are the experiments layer's (armkin/experiments/tables.hpp), found by
// ADL on the result. Returns the exit code.
template <class Result>
int emit(const Result& r, bool json) {
  if (json)
    print_json(to_json(r));
  else
    print_text([&](fmt::memory_buffer& out) { print_table(r, out); });
  return 0;
}

}  // namespace armkin::cli
