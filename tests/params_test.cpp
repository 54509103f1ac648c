// The one parameter list per experiment (src/experiments/params.cpp): marked messages, the typed
// getters' defaults and checks, and the declarations themselves.
#include "armkin/experiments/params.hpp"

#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/settle.hpp"
#include "armkin/ik.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <set>
#include <stdexcept>

#include "parse.hpp"  // the CLI's spelling of a parameter (apps/armkin)

namespace armkin::experiments {
namespace {

template <class F>
std::pair<std::string, std::string> messages_of(F&& f) {
  try {
    f();
  } catch (const ParamError& e) {
    return {e.what(), cli::cli_message(e)};
  }
  ADD_FAILURE() << "no ParamError";
  return {};
}

TEST(Params, MessagesNameTheParameterOrItsFlag) {
  const ParamError e("{unsettled_speed} must be > 0; see {from_} and {a b} {}"_marks);
  EXPECT_STREQ(e.what(), "unsettled_speed must be > 0; see from_ and {a b} {}");
  EXPECT_EQ(cli::cli_message(e), "--unsettled-speed must be > 0; see --from and {a b} {}");
  // A face's spelling gets the declaration (model-diff's positional A), or only the name.
  const ParamSpelling spell = [](const Param& p) { return "<" + p.name + "|" + p.positional + ">"; };
  EXPECT_EQ(render_marked("{a} and {no_such} are empty"_marks, spell), "<a|A> and <no_such|> are empty");
  EXPECT_EQ(render_marked(param_mark("a") + " is empty"), "a is empty");
  EXPECT_EQ(cli::cli_message(ParamError("{a} is empty"_marks)), "A is empty");
}

// A mark is two control characters, never braces: user text that reads "{seed}" is printed as
// typed by both faces, and a mark character in user text is shown as '?', never as a mark.
TEST(Params, BracesInUserTextAreText) {
  const std::string path = "/tmp/{seed}/{poses}/arm.xml";
  const ParamError e(param_mark("model") + " '" + path + "' not found");
  EXPECT_EQ(std::string(e.what()), "model '" + path + "' not found");
  EXPECT_EQ(cli::cli_message(e), "--model '" + path + "' not found");
  EXPECT_EQ(cli::cli_message(ParamError("unknown {fit} "_marks + quoted("{poses}"))), "unknown --fit '{poses}'");
  // Words without a mark, through exact() (an InputError said of a parameter): braces and all.
  EXPECT_EQ(std::string(ParamError::exact("model file '" + path + "' not found").what()), "model file '" + path + "' not found");
  EXPECT_EQ(cli::cli_message(ParamError::exact("model file '" + path + "' not found")), "model file '" + path + "' not found");
  EXPECT_EQ(quoted(std::string("\x01seed\x02")), "'?seed?'");
  EXPECT_EQ(printable(std::string("a\x01seed\x02\n")), "a?seed??");
  EXPECT_EQ(render_marked(std::string("a\x01") + "b \x02 " + param_mark("poses")), "a?b ? poses");
  EXPECT_EQ(marks_of("{poses} and {a b} {}"), param_mark("poses") + " and {a b} {}");
  // Braces are never a mark in a message, with or without marks beside them (only in declared
  // text: a help, a "..."_marks literal).
  EXPECT_EQ(cli::cli_message(ParamError("{seeds} must be from 1 to 100")), "{seeds} must be from 1 to 100");
  EXPECT_EQ(cli::cli_message(ParamError("{seeds} must be from 1 to 100"_marks)), "--seeds must be from 1 to 100");
}

// The chain options' one rule, for both faces: the default end frame, and what is refused.
TEST(Params, ChainSpecResolvesTheEndFrameOnce) {
  using Names = std::optional<std::vector<std::string>>;
  EXPECT_EQ(chain_spec(std::nullopt, std::nullopt, std::nullopt).site, "gripperframe");
  const ChainSpec body = chain_spec(std::nullopt, "gripper", Names({"a", "b"}));
  EXPECT_EQ(body.body, "gripper");
  EXPECT_EQ(body.joints, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(chain_spec("tip", std::nullopt, std::nullopt).site, "tip");
  const std::pair<std::string, std::string> both{"give site or body, not both", "give --site or --body, not both"};
  EXPECT_EQ(messages_of([] { chain_spec("tip", "gripper", std::nullopt); }), both);
  EXPECT_EQ(messages_of([] { chain_spec("", "gripper", std::nullopt); }), both);
  EXPECT_EQ(messages_of([] { chain_spec("", std::nullopt, std::nullopt); }).second,
            "--site is empty; give a site name (or --body)");
  EXPECT_EQ(messages_of([] { chain_spec(std::nullopt, "", std::nullopt); }).first, "body is empty; give a body name");
  EXPECT_EQ(messages_of([] { chain_spec(std::nullopt, std::nullopt, Names(std::vector<std::string>{})); }).first,
            "joints is empty; give joint names, or none for every joint on the path");
  EXPECT_EQ(messages_of([] { chain_spec(std::nullopt, std::nullopt, Names({"a", ""})); }).second,
            "--joints: an empty joint name; give joint names");
}

TEST(Params, GettersApplyDefaultsAndBounds) {
  const ExperimentParams& d = find_experiment("fk-diff")->params();
  Args args(d);
  EXPECT_EQ(args.integer("poses"), 2000);  // the default
  EXPECT_FALSE(args.flag("per_body"));
  args.set("poses", "0");
  EXPECT_EQ(messages_of([&] { args.integer("poses"); }).second, "--poses must be from 1 to 1000000, got 0");
  args.set("poses", "1.5");
  EXPECT_EQ(messages_of([&] { args.integer("poses"); }).first,
            "poses must be a whole number from 1 to 1000000, got '1.5'");
  args.set("seed", "-1");
  EXPECT_EQ(messages_of([&] { args.seed("seed"); }).second,
            "--seed must be a whole number from 0 to 18446744073709551615, got '-1'");
  args.set("per_body", "false");  // Python's per_body=False
  EXPECT_FALSE(args.flag("per_body"));
  args.set("per_body", "true");
  EXPECT_TRUE(args.flag("per_body"));
  EXPECT_THROW(args.set("bogus", "1"), std::logic_error);
}

TEST(Params, EnumChoicesAreCheckedByTheDeclarationInTheEnumsWords) {
  Args args(find_experiment("settle")->params());
  args.set("start", "rest");
  EXPECT_EQ(messages_of([&] { settle_spec().config(args); }).second,
            "--start: unknown start 'rest'; starts: home (the model's qpos0), solution (at rest at the command)");
  args.set("start", "solution");
  EXPECT_EQ(settle_spec().config(args).start, SettleStart::kSolution);
  // The declared method choices are parse_ik_method's names, and a bad one gets its words.
  for (const char* command : {"settle", "ik", "kp-sweep", "ladder"}) {
    const Param* method = find_experiment(command)->params().find("method");
    ASSERT_NE(method, nullptr) << command;
    for (const auto& c : method->choices) EXPECT_EQ(to_string(parse_ik_method(c)), c);
  }
  args.set("method", "lm");
  std::string library;
  try {
    parse_ik_method("lm");
  } catch (const InputError& e) {
    library = e.what();
  }
  EXPECT_EQ(messages_of([&] { settle_spec().config(args); }).second, "--method: " + library);
}

TEST(Params, OneDirectionParser) {
  const IkDirection d = parse_direction("y:0,2,0");
  EXPECT_EQ(d.axis, 1);
  EXPECT_EQ(d.direction_W[1], 2);
  EXPECT_EQ(messages_of([] { parse_direction("w:0,0,1"); }).second, "unknown axis 'w' in --direction; axes: x, y, z");
  EXPECT_EQ(messages_of([] { parse_direction("z:0,0,0"); }).first, "direction must not be the zero vector");
  EXPECT_EQ(messages_of([] { parse_direction("z:0,0"); }).second, "--direction needs 3 numbers, got 2");
}

TEST(Params, EveryDeclarationIsComplete) {
  std::set<std::string> commands;
  for (const auto& e : registry()) {
    const ExperimentParams& d = e.params();
    EXPECT_TRUE(commands.insert(d.command).second) << d.command;
    EXPECT_FALSE(d.help.empty()) << d.command;
    std::set<std::string> names;
    for (const auto& p : d.params) {
      EXPECT_TRUE(names.insert(p.name).second) << d.command << " " << p.name;
      EXPECT_FALSE(p.help.empty()) << d.command << " " << p.name;
      if (p.kind == ArgKind::kChoice && !p.optional) {
        bool found = false;
        for (const auto& c : p.choices) found = found || c == p.default_text;
        EXPECT_TRUE(found) << d.command << " " << p.name;
      }
    }
    EXPECT_EQ(find_experiment(d.command), &e);
  }
  EXPECT_NE(find_experiment("lesson"), nullptr);
  EXPECT_NE(find_experiment("bench"), nullptr);
  EXPECT_THROW(run_experiment("no-such", Args(registry().front().params())), std::logic_error);
}

}  // namespace
}  // namespace armkin::experiments
