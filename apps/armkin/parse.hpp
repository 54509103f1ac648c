// The parsers for text from outside (flag values): number lists, --direction, --seed, and the
// fixed, readable number format of the tables. Standalone (no CLI11), so that the fuzz targets in
// tests/fuzz build them as the command line does.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "armkin/experiments/ik.hpp"
#include "armkin/experiments/params.hpp"
#include "armkin/mujoco/render.hpp"

namespace armkin::cli {

// The CLI's spelling of a declared parameter (armkin/experiments/params.hpp): a positional
// argument's name ("A"), else --name with '_' -> '-' and a Python keyword's trailing '_' dropped
// (from_ -> --from); a flag whose default is true, --no-name (render -> --no-render). The experiments layer gives only the name.
std::string flag_spelling(const experiments::Param& p);
// A ParamError's message with each parameter spelled as its flag ("--poses must be ...").
std::string cli_message(const experiments::ParamError& e);

// "a, b" -> {"a", "b"} (entries trimmed of spaces and tabs; "" -> {}).
std::vector<std::string> split_names(const std::string& text);

// Parses a comma-separated list of finite numbers for `flag`. Throws InputError (naming the flag
// and the bad entry) on an empty list or entry, a non-numeric entry, a non-finite or overflowing
// value, or more than kMaxListEntries entries; with expected > 0, also on a different count.
inline constexpr size_t kMaxListEntries = experiments::kMaxListEntries;
std::vector<double> parse_numbers(const std::string& text, const std::string& flag, size_t expected = 0);

// --direction AXIS:DX,DY,DZ (axis x, y or z; a finite, nonzero vector of any magnitude).
experiments::IkDirection parse_direction(const std::string& text);

// --seed: a whole number from 0 to 2^64-1, decimal. Throws InputError for anything else
// (including a value out of range, which strtoull would clamp).
uint64_t parse_seed(const std::string& text);

}  // namespace armkin::cli
