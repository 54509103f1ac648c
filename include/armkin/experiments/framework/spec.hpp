// One experiment, declared once: its command, summary, fields (bound to the Config's members),
// validation, run and the result's JSON. The registry (armkin/experiments/registry.hpp) lists every
// Spec; both faces iterate it (the CLI's options and Python's keyword arguments come from the
// fields, and each value is read and checked here).
#pragma once

#include <functional>
#include <set>
#include <stdexcept>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "armkin/experiments/framework/field.hpp"
#include "armkin/experiments/params.hpp"

namespace armkin::experiments {

// The parameters the user gave (a flag only when set away from its default): a check across
// fields refuses a value that another would silently override, whichever face it came from.
class Given {
 public:
  explicit Given(const Args& args) {
    for (const auto& p : args.decl().params)
      if (args.given(p.name) && (p.kind != ArgKind::kFlag || args.flag(p.name) != (p.default_text == "true")))
        names_.insert(p.name);
  }
  bool operator()(const std::string& name) const { return names_.count(name) > 0; }

 private:
  std::set<std::string> names_;
};

template <class Config, class Result>
class Spec {
 public:
  struct Decl {
    std::string command;  // the CLI subcommand ("fk-diff"); Python's function is its snake_case
    std::string summary;  // one line: what the experiment does
    std::vector<FieldDecl<Config>> fields;
    std::function<Result(const Config&)> run;
    // The result's JSON; none: the result's own to_json(const Result&).
    std::function<nlohmann::json(const Result&, const Config&)> json = nullptr;
    // Checks across fields (ParamError), with what the user gave.
    std::function<void(const Config&, const Given&)> validate = nullptr;
    bool physics = false;  // the model is simulated (its meshes must load)
    bool chain = true;     // takes the chain options (model, site, body, joints)
    bool model_only = false;  // without the chain options, the model alone
  };

  // Built in the spec's own file, where the result's to_json is declared: the default JSON is
  // bound here, not wherever the registry happens to call it.
  explicit Spec(Decl d) : d_(std::move(d)), params_(make_params(d_)) {
    if constexpr (requires(const Result& r) { to_json(r); })
      if (!d_.json) d_.json = [](const Result& r, const Config&) { return to_json(r); };
  }

  const ExperimentParams& params() const { return params_; }
  const std::string& command() const { return d_.command; }

  // The face's values as a Config: the chain both faces resolved, each field read and checked, and
  // the checks across fields.
  Config config(const Args& args) const {
    Config c{};
    if constexpr (requires { c.chain; }) c.chain = args.chain;
    if constexpr (requires { c.model; }) c.model = args.model;
    for (const auto& f : d_.fields) f.read(args, c);
    if (d_.validate) d_.validate(c, Given(args));
    return c;
  }
  Result run(const Config& c) const { return d_.run(c); }
  nlohmann::json json(const Result& r, const Config& c) const {
    if (d_.json) return d_.json(r, c);
    throw std::logic_error(d_.command + " declares no JSON for its result");
  }
  nlohmann::json run_json(const Args& args) const {
    const Config c = config(args);
    return json(run(c), c);
  }

  // The registry's entry.
  Experiment entry() const {
    return {[this]() -> const ExperimentParams& { return params_; },
            [this](const Args& args) { return run_json(args); }};
  }

 private:
  static ExperimentParams make_params(const Decl& d) {
    std::vector<Param> ps;
    for (const auto& f : d.fields) ps.push_back(f.param);
    ExperimentParams e{d.command, d.summary, std::move(ps), d.physics};
    e.chain = d.chain;
    e.model_only = d.model_only;
    return e;
  }

  Decl d_;
  ExperimentParams params_;
};

}  // namespace armkin::experiments
