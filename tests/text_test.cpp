// The one number formatter and the enum-name tables (armkin/text.hpp), against printf's own text.
#include "armkin/text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "armkin/error.hpp"
#include "armkin/ik.hpp"

namespace armkin {
namespace {

TEST(Text, NumbersPrintAsPrintfDoes) {
  EXPECT_EQ(format_g(1e-5), "1e-05");
  EXPECT_EQ(format_g(-0.01), "-0.01");
  EXPECT_EQ(format_g(0.1, 17), "0.10000000000000001");
  EXPECT_EQ(number_text(2.5e-300), "2.5e-300");
  EXPECT_EQ(format_fixed(0.125, 2), "0.12");  // printf rounds the exact binary value half to even
  EXPECT_EQ(format_sci(-1234.5, 2), "-1.23e+03");
  EXPECT_EQ(format_number("%.1f mm", 19.94), "19.9 mm");
  EXPECT_EQ(format_fixed(std::numeric_limits<double>::infinity(), 3), "inf");
  // Longer than the stack buffer: 1e300 in fixed form has 301 digits before the point.
  const std::string big = format_fixed(1e300, 1);
  EXPECT_EQ(big.size(), 303u);
  EXPECT_EQ(big.substr(0, 4), "1000");
  EXPECT_EQ(big.substr(big.size() - 2), ".0");
}

enum class Colour { kRed, kGreen, kBlue };
constexpr EnumName<Colour> kColours[] = {{Colour::kRed, "red"}, {Colour::kGreen, "green", "the grass"}};

TEST(Text, EnumNamesComeFromOneTable) {
  EXPECT_STREQ(name_of(kColours, Colour::kGreen), "green");
  EXPECT_STREQ(name_of(kColours, Colour::kBlue), "?");  // not in the table
  EXPECT_EQ(parse_name(kColours, "red", "colour", "colours"), Colour::kRed);
  try {
    parse_name(kColours, "blue", "colour", "colours");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "unknown colour 'blue'; colours: red, green (the grass)");
  }
  // A real table: every IK method parses back from its printed name.
  for (IkMethod m : {IkMethod::kDefault, IkMethod::kDls}) EXPECT_EQ(parse_ik_method(to_string(m)), m);
  EXPECT_THROW(parse_ik_method("lm"), InputError);
}

}  // namespace
}  // namespace armkin
