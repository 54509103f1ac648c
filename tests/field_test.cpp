// The framework's fields (armkin/experiments/framework/field.hpp) and specs: the declaration a
// Field makes from its member (the default read from Config{}), the reading of a face's values
// and the bounds of every numeric kind, in the framework's words.
#include "armkin/experiments/framework/field.hpp"

#include <gtest/gtest.h>

#include "armkin/experiments/fk_diff.hpp"
#include "armkin/experiments/framework/spec.hpp"

namespace armkin::experiments {
namespace {

enum class Colour { kRed, kBlue };
constexpr EnumName<Colour> kColours[] = {{Colour::kRed, "red", "warm"}, {Colour::kBlue, "blue", "cold"}};

struct Toy {
  int count = 7;
  uint64_t seed = 3;
  double step = 0.25;
  bool loud = false;
  std::string label = "x";
  Colour colour = Colour::kBlue;
  std::vector<double> list{1.5, 2};
  std::optional<double> gain;
};

struct ToyResult {
  double twice = 0;
};

const Spec<Toy, ToyResult>& toy_spec() {
  static const Spec<Toy, ToyResult> spec({
      .command = "toy",
      .summary = "a toy",
      .fields = {Field(&Toy::count, "count", "how many").bounds(1, 10), seed_field<Toy>(),
                 Field(&Toy::step, "step", "a step").unit("m").bounds(0.0, 1.0), Field(&Toy::loud, "loud", "loud"),
                 Field(&Toy::label, "label", "a label"), Field(&Toy::colour, "colour", "a colour").names(kColours, "colours"),
                 Field(&Toy::list, "list", "a list"), Field(&Toy::gain, "gain", "a gain").at_least(0.0)},
      .run = [](const Toy& t) { return ToyResult{2 * t.step}; },
      .json = [](const ToyResult& r, const Toy&) { return nlohmann::json{{"twice", r.twice}}; },
      .validate =
          [](const Toy& t, const Given&) {
            if (t.loud && t.label == "quiet") throw ParamError("{loud} and {label} quiet disagree"_marks);
          },
      .chain = false,
  });
  return spec;
}

std::string message_of(const Args& args) {
  try {
    toy_spec().config(args);
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

TEST(Field, DefaultsAreReadFromTheConfig) {
  const ExperimentParams& d = toy_spec().params();
  ASSERT_EQ(d.params.size(), 8u);
  EXPECT_EQ(d.find("count")->default_text, "7");
  EXPECT_EQ(d.find("count")->kind, ArgKind::kInt);
  EXPECT_EQ(d.find("count")->max, 10);
  EXPECT_EQ(d.find("seed")->default_text, "3");
  EXPECT_EQ(d.find("seed")->kind, ArgKind::kSeed);
  EXPECT_EQ(d.find("step")->default_text, "0.25");
  EXPECT_EQ(d.find("step")->unit, "m");
  EXPECT_EQ(d.find("loud")->kind, ArgKind::kFlag);
  EXPECT_EQ(d.find("label")->default_text, "x");
  EXPECT_EQ(d.find("colour")->default_text, "blue");
  EXPECT_EQ(d.find("colour")->choices, (std::vector<std::string>{"red", "blue"}));
  EXPECT_EQ(d.find("list")->default_text, "1.5,2");
  EXPECT_TRUE(d.find("gain")->optional);
  EXPECT_FALSE(d.chain);

  const Toy t = toy_spec().config(Args(d));
  EXPECT_EQ(t.count, 7);
  EXPECT_EQ(t.step, 0.25);
  EXPECT_EQ(t.colour, Colour::kBlue);
  EXPECT_EQ(t.list, (std::vector<double>{1.5, 2}));
  EXPECT_FALSE(t.gain);
}

TEST(Field, ValuesAreReadAndChecked) {
  Args args(toy_spec().params());
  args.set("count", "10");
  args.set("step", "1");
  args.set("colour", "red");
  args.set("gain", "4");
  args.set("loud", "true");
  const Toy t = toy_spec().config(args);
  EXPECT_EQ(t.count, 10);
  EXPECT_EQ(t.step, 1.0);
  EXPECT_EQ(t.colour, Colour::kRed);
  EXPECT_EQ(*t.gain, 4.0);
  EXPECT_TRUE(t.loud);
  EXPECT_EQ(toy_spec().run_json(args)["twice"], 2.0);

  // One bad value at a time, each set back to a good one before the next.
  struct Bad {
    const char *param, *bad, *good, *message;
  };
  for (const Bad& b : {Bad{"count", "11", "1", "count must be from 1 to 10, got 11"},
                       Bad{"step", "1.5", "0.5", "step must be from 0 to 1, got 1.5"},
                       Bad{"gain", "-1", "1", "gain must be at least 0, got -1"},
                       Bad{"colour", "green", "red", "unknown colour 'green'; colours: red (warm), blue (cold)"},
                       Bad{"label", "quiet", nullptr, "loud and label quiet disagree"}}) {
    args.set(b.param, b.bad);
    EXPECT_EQ(message_of(args), b.message) << b.param;
    if (b.good) args.set(b.param, b.good);
  }
}

// A migrated experiment's spec: its declaration is what the faces iterate.
TEST(Field, FkDiffSpecDeclaresItsConfig) {
  const auto& spec = fk_diff_spec();
  EXPECT_EQ(spec.command(), "fk-diff");
  EXPECT_EQ(spec.params().find("poses")->default_text, std::to_string(FkDiffConfig{}.poses));
  EXPECT_EQ(spec.params().find("offsets_from")->default_text, "compiled");
  Args args(spec.params());
  args.set("per_body", "true");
  args.set("reader", "urdfdom");
  const FkDiffConfig c = spec.config(args);
  EXPECT_TRUE(c.per_body);
  EXPECT_EQ(c.reader, Reader::kUrdfdom);
}

// What the user gave: a value given (even the default's), a flag only when set (Python's False
// reaches the framework as "false"), nothing else.
TEST(Field, GivenNamesWhatTheUserGave) {
  Args args(toy_spec().params());
  args.set("count", "3");
  args.set("step", "0.25");  // the default's value, given all the same
  args.set("loud", "false");
  const Given given(args);
  EXPECT_TRUE(given("count"));
  EXPECT_TRUE(given("step"));
  EXPECT_FALSE(given("loud"));
  EXPECT_FALSE(given("label"));
  args.set("loud", "true");
  EXPECT_TRUE(Given(args)("loud"));
}

}  // namespace
}  // namespace armkin::experiments
