// One way to print an experiment's result: the JSON object with --json, else the table.
#pragma once

#include "cli.hpp"
#include "cmd_bench.hpp"
#include "cmd_ik.hpp"
#include "cmd_jacobian.hpp"
#include "cmd_settle.hpp"
#include "cmd_workspace.hpp"
#include "report.hpp"

namespace armkin::cli {

// Defined after every to_json / print_table overload is declared, so that the calls below see
// them all (they live in armkin::cli, the results in armkin::experiments: no ADL). Returns the
// exit code.
template <class Result>
int emit(const Result& r, bool json) {
  if (json)
    print_json(to_json(r));
  else
    print_table(r);
  return 0;
}

}  // namespace armkin::cli
