// A parameter bound to its Config member: the name, unit, typed bounds, choices and help, and the
// default read from Config{} (written once, in the struct). A Field makes the declaration both
// faces iterate (Param) and reads the value the face handed over into the member, checking its
// bounds with the framework's words: "{poses} must be from 1 to 1000000, got 0".
#pragma once

#include <concepts>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "armkin/experiments/limits.hpp"
#include "armkin/experiments/params.hpp"
#include "armkin/spatial.hpp"
#include "armkin/text.hpp"

namespace armkin::experiments {

// The text of a default as the CLI takes it ("2000", "0.01", "a,b").
std::string default_text(bool v);
std::string default_text(int64_t v);
std::string default_text(uint64_t v);
std::string default_text(double v);
std::string default_text(const std::string& v);
std::string default_text(const std::vector<double>& v);
std::string default_text(const Vec3& v);
std::string default_text(const std::vector<std::string>& v);
std::string default_text(const IkDirection& v);

// Throws ParamError "{name} must be from LO to HI, got V" (a real parameter's bounds).
void check_real_bounds(const std::string& name, double v, std::optional<double> lo, std::optional<double> hi);

// Throws ParamError "{name} must be from LO to HI, got V" (an integer parameter's bounds).
void check_int_bounds(const std::string& name, long long v, long long lo, long long hi);

// One field of a Config, type-erased: its declaration and its reader.
template <class Config>
struct FieldDecl {
  Param param;
  std::function<void(const Args&, Config&)> read;
};

template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};

// Field<Config, T>: T is the member's type; std::optional<T> makes a parameter absent unless given
// (Python None). Numbers take bounds of their own type; an enum takes its name table (choices).
template <class Config, class T>
class Field {
  template <class U>
  struct value_of {
    using type = U;
  };
  template <class U>
  struct value_of<std::optional<U>> {
    using type = U;
  };

 public:
  using Value = typename value_of<T>::type;

  Field(T Config::*member, std::string name, std::string help)
      : member_(member), name_(std::move(name)), help_(std::move(help)) {}

  Field& unit(std::string u) {
    unit_ = std::move(u);
    return *this;
  }
  // Inclusive bounds (numbers only).
  Field& bounds(Value lo, Value hi) requires std::is_arithmetic_v<Value> {
    lo_ = lo;
    hi_ = hi;
    return *this;
  }
  Field& at_least(Value lo) requires std::is_arithmetic_v<Value> {
    lo_ = lo;
    return *this;
  }
  // Text chosen from a list (a kText member checked against it).
  Field& choices(std::vector<std::string> c) requires std::same_as<Value, std::string> {
    choices_ = std::move(c);
    return *this;
  }
  // An enum's name table: the choices, and an unknown value answered in the table's words,
  // "unknown {offsets_from} 'x'; sources: compiled (MuJoCo's compiled model), text (...)".
  template <std::size_t N>
  Field& names(const EnumName<Value> (&table)[N], std::string plural) requires std::is_enum_v<Value> {
    set_table(table);
    parse_enum_ = [&table, what = param_mark(name_), plural = std::move(plural)](const std::string& text) {
      return parse_param_name(table, text, what, plural.c_str());
    };
    return *this;
  }
  // The same, checked as a declared choice: "{start}: unknown start 'x'; starts: home (...), ...".
  template <std::size_t N>
  Field& named_choice(const EnumName<Value> (&table)[N], std::string what, std::string plural)
    requires std::is_enum_v<Value>
  {
    set_table(table);
    what_ = std::move(what);
    plural_ = std::move(plural);
    parse_enum_ = [&table](const std::string& text) { return parse_name(table, text, "", ""); };
    return *this;
  }
  // Absent unless given (Python None), the Config's own default then standing: a list whose
  // default the run chooses (eps-sweep's steps), or a choice that means "as the model says".
  Field& optional() {
    optional_ = true;
    return *this;
  }
  // A CLI positional argument ("A"): required in both faces.
  Field& positional(std::string p) {
    positional_ = std::move(p);
    return *this;
  }

  Param param() const {
    Param p;
    p.name = name_;
    p.unit = unit_;
    p.help = help_;
    p.positional = positional_;
    p.choices = choices_;
    p.choice_notes = notes_;
    p.choice_what = what_;
    p.choice_plural = plural_;
    p.kind = kind();
    if constexpr (std::is_arithmetic_v<Value> && !std::is_same_v<Value, bool>) {
      if (p.kind == ArgKind::kInt) {
        p.min = lo_ ? static_cast<double>(*lo_) : 0;
        p.max = hi_ ? static_cast<double>(*hi_) : 0;
      }
    }
    const Config defaults{};
    if (optional_) {
      p.optional = true;
    } else if constexpr (is_optional<T>::value) {
      p.optional = true;
    } else if constexpr (std::is_enum_v<Value>) {
      p.default_text = enum_text_(defaults.*member_);
    } else if constexpr (std::is_same_v<Value, bool>) {
      // A flag: false unless given; a default-true one is "true" (the CLI's --no-NAME turns it off).
      p.default_text = defaults.*member_ ? "true" : "";
    } else if constexpr (std::is_integral_v<Value> && std::is_signed_v<Value>) {
      p.default_text = default_text(static_cast<int64_t>(defaults.*member_));
    } else {
      p.default_text = default_text(defaults.*member_);
    }
    return p;
  }

  void read(const Args& args, Config& c) const {
    if (optional_ || is_optional<T>::value) {
      if (!args.given(name_)) return;
    }
    (c.*member_) = get(args);
  }

  operator FieldDecl<Config>() const {  // NOLINT: a Field is listed where its declaration goes
    return {param(), [f = *this](const Args& args, Config& c) { f.read(args, c); }};
  }

 private:
  template <std::size_t N>
  void set_table(const EnumName<Value> (&table)[N]) {
    std::vector<std::string> c, notes;
    for (const auto& n : table) {
      c.push_back(n.name);
      notes.push_back(n.note ? n.note : "");
    }
    choices_ = std::move(c);
    notes_ = std::move(notes);
    enum_text_ = [&table](Value v) { return std::string(name_of(table, v)); };
  }

  ArgKind kind() const {
    if constexpr (std::is_same_v<Value, bool>) return ArgKind::kFlag;
    else if constexpr (std::is_same_v<Value, uint64_t>) return ArgKind::kSeed;
    else if constexpr (std::is_integral_v<Value>) return ArgKind::kInt;
    else if constexpr (std::is_floating_point_v<Value>) return ArgKind::kReal;
    else if constexpr (std::is_enum_v<Value>) return ArgKind::kChoice;
    else if constexpr (std::is_same_v<Value, std::string>) return choices_.empty() ? ArgKind::kText : ArgKind::kChoice;
    else if constexpr (std::is_same_v<Value, std::vector<double>>) return ArgKind::kNumbers;
    else if constexpr (std::is_same_v<Value, Vec3>) return ArgKind::kVec3;
    else if constexpr (std::is_same_v<Value, std::vector<std::string>>) return ArgKind::kNames;
    else if constexpr (std::is_same_v<Value, IkDirection>) return ArgKind::kDirection;
    else static_assert(sizeof(Value) == 0, "a Field of an unsupported type");
  }

  Value get(const Args& args) const {
    if constexpr (std::is_same_v<Value, bool>) {
      return args.flag(name_);
    } else if constexpr (std::is_same_v<Value, uint64_t>) {
      return args.seed(name_);
    } else if constexpr (std::is_integral_v<Value>) {
      return static_cast<Value>(args.integer(name_));  // bounds checked by the declaration's min, max
    } else if constexpr (std::is_floating_point_v<Value>) {
      const double v = args.real(name_);
      check_real_bounds(name_, v, lo_ ? std::optional<double>(*lo_) : std::nullopt,
                        hi_ ? std::optional<double>(*hi_) : std::nullopt);
      return v;
    } else if constexpr (std::is_enum_v<Value>) {
      // named_choice: checked by the declared choices first; names: in the table's own words.
      return parse_enum_(what_.empty() ? args.text(name_) : args.choice(name_));
    } else if constexpr (std::is_same_v<Value, std::string>) {
      return choices_.empty() ? args.text(name_) : args.choice(name_);
    } else if constexpr (std::is_same_v<Value, std::vector<double>>) {
      return args.numbers(name_);
    } else if constexpr (std::is_same_v<Value, Vec3>) {
      return args.vec3(name_);
    } else if constexpr (std::is_same_v<Value, std::vector<std::string>>) {
      return args.names(name_);
    } else {
      return args.direction(name_);
    }
  }

  T Config::*member_;
  std::string name_, help_, unit_, positional_;
  bool optional_ = false;
  std::optional<Value> lo_, hi_;
  std::vector<std::string> choices_, notes_;
  std::string what_, plural_;
  std::function<Value(const std::string&)> parse_enum_;
  std::function<std::string(Value)> enum_text_;
};

template <class Config, class T>
Field(T Config::*, std::string, std::string) -> Field<Config, T>;

// A field whose member has no Field type of its own (break's swap pair): its declaration and reader.
template <class Config>
FieldDecl<Config> custom_field(Param p, std::function<void(const Args&, Config&)> read) {
  return {std::move(p), std::move(read)};
}

// The fragments most experiments share. Each binds the same-named member of the Config.
template <class Config>
Field<Config, uint64_t> seed_field() {
  return Field(&Config::seed, "seed", "random seed");
}
template <class Config>
Field<Config, int> poses_field(int max, std::string help = "number of random poses") {
  return std::move(Field(&Config::poses, "poses", std::move(help)).bounds(1, max));
}
// poses and seed: all that jacobian-diff and rank take.
template <class Config>
std::vector<FieldDecl<Config>> poses_and_seed(int max) {
  return {poses_field<Config>(max), seed_field<Config>()};
}
template <class Config>
Field<Config, int> targets_field(int max, std::string help) {
  return std::move(Field(&Config::targets, "targets", std::move(help)).bounds(1, max));
}

// The threads a run splits over (1 to kMaxThreads, armkin/experiments/limits.hpp).
template <class Config>
Field<Config, int> threads_field() {
  return std::move(Field(&Config::threads, "threads", "threads").bounds(1, kMaxThreads));
}

// The IK solver (ik, and the settle family's solutions): ik_method_param's choices, read by
// parse_ik_method (the declared choices checked first, in their words).
template <class Config>
FieldDecl<Config> ik_method_field(std::string help) {
  return custom_field<Config>(ik_method_param(std::move(help)), [](const Args& args, Config& c) {
    c.method = parse_ik_method(args.choice("method"));
  });
}

}  // namespace armkin::experiments
