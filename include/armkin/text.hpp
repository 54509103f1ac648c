// Numbers and enum values as text: the one place armkin formats them.
//
// Numbers: one printf-style implementation (format_number) and the named forms every layer uses;
// the CLI's sci/mm/num are wrappers over them; messages' number_text takes to_chars' digits. Enums: one
// table per enum of (value, name[, note]); to_string and parse_* are one-line wrappers over
// name_of and parse_name, and an unknown name's error lists the table's names.
#pragma once

#include <cstddef>
#include <string>

namespace armkin {

// One number through a printf format with a single double conversion ("%.1f mm", "%.3g°").
std::string format_number(const char* format, double v);
// printf's %.<precision>g: 6 is plain %g (0, -0.01, 1e-05); 17 round-trips every double.
std::string format_g(double v, int precision = 6);
// printf's %.<digits>f and %.<digits>e.
std::string format_fixed(double v, int digits);
std::string format_sci(double v, int digits);
// A length in millimetres from metres: "0.22 mm".
std::string format_mm(double metres, int digits = 2);
// A fixed, readable form of bounded length: "0.2000" (fixed, `digits` decimals) for magnitudes from
// 1e-3 to 1e6, "1.0000e+300" beyond them, "nan"/"inf"/"-inf" for non-finite (the tables' num).
std::string format_readable(double v, int digits = 4);

// One row of an enum's name table; the note, when there is one, follows the name in the error's
// list ("home (the model's qpos0)").
template <class E>
struct EnumName {
  E value;
  const char* name;
  const char* note = nullptr;
};

namespace detail {
// "unknown <what> '<text>'; <plural>: a, b (note), c".
[[noreturn]] void throw_unknown_name(const std::string& what, const std::string& text, const char* plural,
                                     const std::string& choices);
}  // namespace detail

// The name of `value` in its table; "?" for a value the table does not hold.
template <class E, std::size_t N>
const char* name_of(const EnumName<E> (&names)[N], E value) {
  for (const auto& n : names)
    if (n.value == value) return n.name;
  return "?";
}

// The value named `text`; otherwise InputError "unknown <what> '<text>'; <plural>: <the names>".
template <class E, std::size_t N>
E parse_name(const EnumName<E> (&names)[N], const std::string& text, const std::string& what, const char* plural) {
  std::string choices;
  for (const auto& n : names) {
    if (text == n.name) return n.value;
    if (!choices.empty()) choices += ", ";
    choices += n.name;
    if (n.note) choices += std::string(" (") + n.note + ")";
  }
  detail::throw_unknown_name(what, text, plural, choices);
}

}  // namespace armkin
