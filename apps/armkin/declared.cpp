#include "declared.hpp"

namespace armkin::cli {

std::map<std::string, CLI::Option*> add_declared_options(CLI::App* sub, const std::shared_ptr<experiments::Args>& args) {
  std::map<std::string, CLI::Option*> out;
  for (const auto& p : args->decl().params) {
    // It names the unit where there is one, and other parameters as "{name}": here their flags.
    const std::string help = experiments::render_marked(experiments::marks_of(p.help), flag_spelling);
    const std::string name = p.name;
    CLI::Option* opt = nullptr;
    if (p.kind == experiments::ArgKind::kFlag) {
      // A default-true flag is given to turn it off (--no-render: "leave out the pictures ...").
      const bool negated = p.default_text == "true";
      opt = sub->add_flag_callback(
          flag_spelling(p), [args, name, negated] { args->set(name, negated ? "false" : "true"); },
          negated ? "leave out " + help : help);
    } else {
      opt = sub->add_option_function<std::string>(
          flag_spelling(p), [args, name](const std::string& text) { args->set(name, text); }, help);
      // The value's type as CLI11 names it in --help (the text is parsed by the experiments layer).
      if (p.kind == experiments::ArgKind::kInt || p.kind == experiments::ArgKind::kSeed)
        opt->type_name("INT");
      else if (p.kind == experiments::ArgKind::kReal)
        opt->type_name("FLOAT");
      if (p.required())
        opt->required();
      else if (!p.optional)
        opt->default_str(p.default_text);
    }
    out[p.name] = opt;
  }
  return out;
}

}  // namespace armkin::cli
