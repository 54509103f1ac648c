// One parameter list per experiment: each parameter's name, kind, default, unit, bounds and help,
// declared once beside the experiment's Config struct. The CLI registers its options from it
// (apps/armkin/declared.cpp), Python builds its keyword arguments, docstrings and stubs from it
// (armkin.experiments, scripts/gen-stubs.py), and both hand the values over as text (Args), which
// the typed getters below parse and check: the same words whichever face the value came from.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/error.hpp"
#include "armkin/experiments/ik.hpp"
#include "armkin/spatial.hpp"
#include "armkin/text.hpp"

namespace armkin::experiments {

enum class ArgKind {
  kFlag,       // true when given (CLI: a flag; Python: bool); default "true": the CLI's --no-NAME
  kInt,        // a whole number within [min, max]
  kSeed,       // a whole number from 0 to 2^64-1
  kReal,       // a finite number
  kText,       // any text
  kNumbers,    // a comma-separated list of finite numbers (Python: a sequence)
  kVec3,       // three finite numbers
  kNames,      // a comma-separated list of names (Python: a sequence of str)
  kChoice,     // one of `choices`
  kDirection,  // AXIS:DX,DY,DZ (Python: (axis, (dx, dy, dz)))
};
const char* to_string(ArgKind kind);

struct Param {
  Param() = default;
  Param(std::string name_, ArgKind kind_, std::string default_text_, std::string unit_, double min_, double max_,
        std::vector<std::string> choices_, std::string help_, std::string positional_ = "", bool optional_ = false)
      : name(std::move(name_)), kind(kind_), default_text(std::move(default_text_)), unit(std::move(unit_)), min(min_),
        max(max_), choices(std::move(choices_)), help(std::move(help_)), positional(std::move(positional_)),
        optional(optional_) {}
  std::string name;          // the Python keyword (snake_case); the CLI spells its option (apps/armkin/parse.hpp)
  ArgKind kind = ArgKind::kText;
  std::string default_text;  // the default as the CLI would take it; "" with optional: none
  std::string unit;          // SI unit of the value ("m", "s", "N m/rad"), or ""
  double min = 0, max = 0;   // bounds of kInt (both 0: none)
  std::vector<std::string> choices;  // kChoice
  std::string help;          // may name another parameter as "{name}" (each face spells it)
  std::string positional;    // a CLI positional argument's name ("A"), "" for an option
  bool optional = false;     // no default: absent unless given (Python None)
  // A kChoice read as an enum (named_choice): an unknown value is answered in the enum's words,
  // "{start}: unknown start 'x'; starts: home (the model's qpos0), solution (...)".
  std::string choice_what;
  std::string choice_plural;
  std::vector<std::string> choice_notes;  // one per choice ("" none)

  // A CLI positional argument: required, and positional in Python too.
  bool required() const { return !positional.empty(); }
};

// A kChoice parameter whose choices are an enum's name table (armkin/text.hpp), with the table's
// words for an unknown value: one list for the declaration, its check and the parse after it.
template <class E, std::size_t N>
Param named_choice(Param p, const EnumName<E> (&names)[N], std::string what, std::string plural) {
  p.kind = ArgKind::kChoice;
  p.choices.clear();
  p.choice_notes.clear();
  for (const auto& n : names) {
    p.choices.push_back(n.name);
    p.choice_notes.push_back(n.note ? n.note : "");
  }
  p.choice_what = std::move(what);
  p.choice_plural = std::move(plural);
  return p;
}

// The IK solver (ik, and the settle family's solutions): default or dls, an unknown one answered
// in parse_ik_method's words ("{method}: unknown IK method 'x'; methods: default, dls").
Param ik_method_param(std::string help);

struct ExperimentParams {
  ExperimentParams(std::string command_, std::string help_, std::vector<Param> params_, bool physics_ = false)
      : command(std::move(command_)), help(std::move(help_)), params(std::move(params_)), physics(physics_) {}
  std::string command;  // the CLI subcommand ("fk-diff")
  std::string help;     // one line: what the experiment does
  std::vector<Param> params;
  bool physics = false;  // the model is simulated (its meshes must load: mj::ModelUse::kPhysics)
  bool chain = true;     // takes the chain options (model, site, body, joints)
  bool model_only = false;  // without the chain options, the model alone (lesson: its own frames)
  const Param* find(const std::string& name) const;
  std::string python_name() const;  // "fk_diff"; "break_" for break (a Python keyword)
};

// A parameter named in a message is a mark: its name between kMarkOpen and kMarkClose, two
// control characters that user text never holds once it passes through the message builders
// (quoted() turns every control character into '?'), so that a path or a value reading "{seed}"
// is printed as typed, never as a parameter. Each face spells the marks (render_marked).
inline constexpr char kMarkOpen = '\x01';
inline constexpr char kMarkClose = '\x02';
// The mark of one parameter: param_mark("poses").
std::string param_mark(std::string_view name);
// Declared text that writes a mark as {name} ("give {data} or {simulate}, not both"): each such
// pair of braces a mark, every other character as written. For a help, and for a message's
// literal, "..."_marks, which only a literal can be: user text never becomes a mark.
std::string marks_of(std::string_view declared);
inline std::string operator""_marks(const char* text, std::size_t size) { return marks_of({text, size}); }

// A bad parameter value. The message holds its parameters as marks (param_mark, "..."_marks:
// "{targets}"_marks + " must be from 1 to 100000, got 0"); what() shows the name ("targets must
// be ..."), and a face that spells parameters otherwise renders marked() with its spelling (the
// CLI: its flag, "--targets must be ...", apps/armkin/parse.hpp), so that each face names what
// its user typed.
class ParamError : public InputError {
 public:
  // The message as it is: its marks (param_mark, "..."_marks) are marks, its braces text.
  explicit ParamError(const std::string& marked);
  // The same, said where a message is passed on (an InputError said of a parameter).
  static ParamError exact(const std::string& marked);
  const std::string& marked() const { return marked_; }

 private:
  std::string marked_;
};

// How a face spells a parameter: given its declaration (every declaration is searched for the
// marked name; a Param holding only the name when none declares it).
using ParamSpelling = std::function<std::string(const Param&)>;
// Each mark -> spell(its Param), or the name itself without a spelling (Python's words); a
// stray mark character -> '?'.
std::string render_marked(const std::string& marked, const ParamSpelling& spell = nullptr);

// The values given to one run of an experiment, as text, and the chain both faces resolve.
class Args {
 public:
  explicit Args(const ExperimentParams& decl) : decl_(&decl) {}
  std::string model;  // the model file ("" the embedded SO-101)
  ChainSpec chain;

  // Throws std::logic_error for a name the declaration lacks (a bug, not bad input).
  void set(const std::string& name, std::string text);
  bool given(const std::string& name) const;
  const ExperimentParams& decl() const { return *decl_; }

  // Each getter parses the given text (or the default) by the parameter's kind and throws
  // ParamError naming the parameter. An optional parameter not given has no value: check given().
  bool flag(const std::string& name) const;
  int64_t integer(const std::string& name) const;
  uint64_t seed(const std::string& name) const;
  double real(const std::string& name) const;
  // A number, NaN and the infinities included: for a parameter whose range check (with its own
  // words) comes later.
  double number(const std::string& name) const;
  std::string text(const std::string& name) const;
  std::string choice(const std::string& name) const;
  // A named_choice parameter's value as its enum (checked by choice(): parse_name cannot fail).
  template <class E, std::size_t N>
  E named(const std::string& name, const EnumName<E> (&names)[N]) const {
    return parse_name(names, choice(name), name, "");
  }
  std::vector<double> numbers(const std::string& name) const;
  Vec3 vec3(const std::string& name) const;
  std::vector<std::string> names(const std::string& name) const;
  IkDirection direction(const std::string& name) const;

 private:
  const Param& param(const std::string& name) const;
  std::string value(const Param& p) const;
  const ExperimentParams* decl_;
  std::map<std::string, std::string> given_;
};

// The chain both faces resolve from what their user gave (nullopt: not given): the end frame is
// `site`, "gripperframe" when neither site nor body is given; `joints` the coordinates (nullopt:
// every joint on the path). Throws ParamError naming them for site and body both given, or an
// empty site, body, joint list or joint name (each would read as "not given").
ChainSpec chain_spec(const std::optional<std::string>& site, const std::optional<std::string>& body,
                     const std::optional<std::vector<std::string>>& joints);

// A Config holding the model and chain both faces resolved, for the experiment to fill in.
template <class Config>
Config chain_config(const Args& args) {
  Config c;
  c.model = args.model;
  c.chain = args.chain;
  return c;
}

// Text parsers shared by every face: the messages name the parameter as "{name}".
// A comma-separated list of finite numbers (expected > 0: exactly that many).
inline constexpr size_t kMaxListEntries = 1000;
std::vector<double> parse_numbers(const std::string& text, const std::string& name, size_t expected = 0);
// AXIS:DX,DY,DZ (axis x, y or z; a finite, nonzero vector of any magnitude).
IkDirection parse_direction(const std::string& text, const std::string& name = "direction");
// A whole number from 0 to 2^64-1, decimal.
uint64_t parse_seed(const std::string& text, const std::string& name = "seed");
// "a, b" -> {"a", "b"} (entries trimmed of spaces and tabs; "" -> {}).
std::vector<std::string> split_names(const std::string& text);
// User text as a message shows it: every control character (a mark's among them) as '?'.
std::string printable(const std::string& s);
// An entry quoted back in an error: at most 40 characters, printable().
std::string quoted(const std::string& s);

// parse_name (armkin/text.hpp) for a parameter's value: `what` is marked ("{fit}"), and the error
// a ParamError, so that each face names what its user typed.
template <class E, std::size_t N>
E parse_param_name(const EnumName<E> (&names)[N], const std::string& text, const std::string& what,
                   const char* plural) {
  try {
    return parse_name(names, printable(text), what, plural);  // no name holds a control character
  } catch (const ParamError&) {
    throw;
  } catch (const InputError& e) {
    throw ParamError::exact(e.what());
  }
}

// A check that names no parameter (the model's, the renderer's), said of the one checked:
// "{pose}: joint ..."; a ParamError passes unchanged.
template <class F>
decltype(auto) of_param(const std::string& name, F&& check) {
  try {
    return check();
  } catch (const ParamError&) {
    throw;
  } catch (const InputError& e) {
    throw ParamError::exact(param_mark(name) + ": " + e.what());
  }
}

// The one writer's words (armkin/files.hpp), given the parameter's mark as their flag ("{out}
// '/x/a.png': the folder ..."), as a ParamError, so that each face spells the parameter; the rest
// of the message (a user's path) is kept as written.
template <class F>
decltype(auto) as_param(F&& f) {
  try {
    return f();
  } catch (const ParamError&) {
    throw;
  } catch (const InputError& e) {
    throw ParamError::exact(e.what());
  }
}

// Every declared experiment, in the CLI's order (the registry, src/experiments/registry.cpp; a
// Spec's entry() or a declaration and its run), and one run of one: the JSON its --json prints.
struct Experiment {
  std::function<const ExperimentParams&()> params;
  std::function<nlohmann::json(const Args& args)> run;
};
const std::vector<Experiment>& registry();
const Experiment* find_experiment(const std::string& command);
nlohmann::json run_experiment(const std::string& command, const Args& args);

// The declarations as JSON (for the stub generator and the drift tests).
nlohmann::json params_json();

}  // namespace armkin::experiments
